// The frame rate in the bar: frames counted over about half a second, as `orrery view`'s
// title shows it, so the number is steady enough to read.
import { element, setText } from './dom.js';

const INTERVAL = 0.5; // seconds

export class FrameRate {
    constructor() {
        this.element = element('span', {
            id: 'orrery-fps',
            className: 'orrery-readout',
            title: 'frames per second',
            textContent: '— fps',
        });
        this.frames = 0;
        this.seconds = 0;
    }

    frame(dt) {
        ++this.frames;
        this.seconds += dt;
        if (this.seconds < INTERVAL) return;
        setText(this.element, `${Math.round(this.frames / this.seconds)} fps`);
        this.frames = 0;
        this.seconds = 0;
    }
}
