// The keyboard: bound keys run their action once per press (not on auto-repeat, as GLFW's
// PRESS), and the walking keys are held state read every frame.
import { bindingForEvent } from './key_bindings.js';

// Physical keys, so that WASD sits under the same fingers on any layout.
const WALK = {
    KeyW: [1, 0, 0],
    ArrowUp: [1, 0, 0],
    KeyS: [-1, 0, 0],
    ArrowDown: [-1, 0, 0],
    KeyD: [0, 1, 0],
    ArrowRight: [0, 1, 0],
    KeyA: [0, -1, 0],
    ArrowLeft: [0, -1, 0],
    Space: [0, 0, 1],
    ShiftLeft: [0, 0, -1],
    ShiftRight: [0, 0, -1],
};

// A form control keeps the keys it uses itself (arrows on the slider, letters in the select).
function ownedByControl(event) {
    const tag = event.target && event.target.tagName;
    if (tag === 'SELECT' || tag === 'TEXTAREA') return true;
    return tag === 'INPUT' && event.code.startsWith('Arrow');
}

export class KeyInput {
    // `run(binding)` does a binding's action.
    constructor(target, run) {
        this.held = new Set();
        target.addEventListener('keydown', (e) => this.down(e, run));
        target.addEventListener('keyup', (e) => this.held.delete(e.code));
        // Keys released while the page had no focus never send their keyup.
        target.addEventListener('blur', () => this.held.clear());
    }

    down(event, run) {
        if (event.ctrlKey || event.metaKey || event.altKey || ownedByControl(event)) return;
        if (WALK[event.code]) {
            this.held.add(event.code);
            event.preventDefault();
        }
        const binding = bindingForEvent(event);
        if (!binding) return;
        event.preventDefault();
        if (!event.repeat) run(binding);
    }

    // The held walking keys as -1, 0 or 1 along forward, right and up.
    walkAxes() {
        const sum = [0, 0, 0];
        for (const code of this.held) WALK[code].forEach((v, i) => (sum[i] += v));
        return sum.map((v) => Math.sign(v));
    }
}
