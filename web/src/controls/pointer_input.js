// The mouse and touch on the canvas, through pointer events: a left drag or one finger looks
// (FPS) or orbits, the wheel or a pinch zooms (orbit) or changes the walking speed (FPS), and
// a right or middle drag or two fingers moving together pan.

const PIXELS_PER_WHEEL_STEP = 100; // Chromium's and Firefox's deltaY for one notch
const LINES_PER_WHEEL_STEP = 3;

function wheelSteps(event) {
    if (event.deltaMode === 1) return -event.deltaY / LINES_PER_WHEEL_STEP;
    if (event.deltaMode === 2) return -event.deltaY;
    return -event.deltaY / PIXELS_PER_WHEEL_STEP;
}

function centreAndSpread(points) {
    const [a, b] = points;
    return {
        x: (a.x + b.x) / 2,
        y: (a.y + b.y) / 2,
        spread: Math.hypot(a.x - b.x, a.y - b.y),
    };
}

export class PointerInput {
    constructor(canvas, rig) {
        this.canvas = canvas;
        this.rig = rig;
        this.pointers = new Map(); // pointerId -> { x, y, pan }
        // The page's own gestures (scroll, browser zoom) would fight ours over the canvas.
        canvas.style.touchAction = 'none';
        canvas.addEventListener('pointerdown', (e) => this.down(e));
        canvas.addEventListener('pointermove', (e) => this.move(e));
        canvas.addEventListener('pointerup', (e) => this.up(e));
        canvas.addEventListener('pointercancel', (e) => this.up(e));
        canvas.addEventListener('contextmenu', (e) => e.preventDefault());
        canvas.addEventListener('wheel', (e) => this.wheel(e), { passive: false });
    }

    down(event) {
        if (event.pointerType === 'mouse' && event.button > 2) return;
        const pan = event.pointerType === 'mouse' && event.button !== 0;
        this.pointers.set(event.pointerId, { x: event.clientX, y: event.clientY, pan });
        // The drag goes on outside the canvas; a pointer the browser no longer tracks cannot be
        // captured, and then the drag simply ends at the canvas' edge.
        try {
            this.canvas.setPointerCapture(event.pointerId);
        } catch {
            // nothing to capture
        }
        // Keys go to the page, not to the last button clicked.
        if (document.activeElement && document.activeElement.blur) document.activeElement.blur();
        event.preventDefault();
    }

    move(event) {
        const p = this.pointers.get(event.pointerId);
        if (!p) return;
        const before = [...this.pointers.values()].map((q) => ({ x: q.x, y: q.y }));
        const dx = event.clientX - p.x;
        const dy = event.clientY - p.y;
        p.x = event.clientX;
        p.y = event.clientY;
        if (this.pointers.size >= 2) return this.twoFingers(before);
        const height = this.canvas.clientHeight;
        if (p.pan) this.rig.pan(dx, dy, height);
        else this.rig.drag(dx, dy);
    }

    // Two fingers: the change of their spread zooms, the move of their centre pans.
    twoFingers(before) {
        const after = [...this.pointers.values()];
        const a = centreAndSpread(before.slice(0, 2));
        const b = centreAndSpread(after.slice(0, 2));
        if (a.spread > 0 && b.spread > 0) this.rig.pinch(b.spread / a.spread);
        this.rig.pan(b.x - a.x, b.y - a.y, this.canvas.clientHeight);
    }

    up(event) {
        this.pointers.delete(event.pointerId);
    }

    wheel(event) {
        event.preventDefault();
        this.rig.wheel(wheelSteps(event));
    }
}
