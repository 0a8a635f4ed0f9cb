// The help overlay (F1, H): every key as `orrery view`'s help lists it, and the mouse and touch
// gestures. It lies over the canvas while open, the one thing ever drawn over it, and is
// hidden otherwise so that a screenshot of the canvas is the frame.
import { element } from './dom.js';
import { keyHelpLines } from './key_bindings.js';

const POINTER_LINES = [
    ['mouse', 'left-drag looks (FPS) or orbits; wheel zooms (orbit) or sets the walk speed (FPS)'],
    ['', 'right- or middle-drag pans'],
    ['touch', 'one finger looks (FPS) or orbits; pinch zooms (orbit) or walks (FPS)'],
    ['', 'two fingers moving together pan'],
    ['W A S D', 'move (FPS camera); the arrow keys too'],
    ['Space / Shift', 'up / down (FPS camera)'],
];

function row([keys, what]) {
    return element('tr', {}, [
        element('th', { textContent: keys }),
        element('td', { textContent: what }),
    ]);
}

function table(lines) {
    return element('table', {}, lines.map(row));
}

export class HelpOverlay {
    constructor(canvas) {
        this.canvas = canvas;
        this.element = element(
            'div',
            { id: 'orrery-help', role: 'dialog', 'aria-label': 'controls', hidden: true },
            [
                element('h2', { textContent: 'Controls' }),
                table(POINTER_LINES),
                table(keyHelpLines()),
                element('p', { textContent: 'Click here or press Esc to close.' }),
            ],
        );
        this.element.addEventListener('click', () => this.show(false));
    }

    get open() {
        return !this.element.hidden;
    }

    toggle() {
        this.show(!this.open);
    }

    show(on) {
        this.element.hidden = !on;
        this.place();
    }

    // Over the canvas wherever the page's layout has put it.
    place() {
        if (!this.open) return;
        const r = this.canvas.getBoundingClientRect();
        const s = this.element.style;
        const px = (v) => `${Math.round(v)}px`;
        [s.left, s.top, s.width, s.height] = [px(r.left), px(r.top), px(r.width), px(r.height)];
    }
}
