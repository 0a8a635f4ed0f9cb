// The frame rate in the bar: frames counted over about half a second and the mean frame time,
// as `orrery view`'s title shows them, so the numbers are steady enough to read.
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
        const fps = Math.round(this.frames / this.seconds);
        const ms = ((1000 * this.seconds) / this.frames).toFixed(1);
        setText(this.element, `${fps} fps  ${ms} ms`);
        this.frames = 0;
        this.seconds = 0;
    }
}
