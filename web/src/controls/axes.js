// The axes `orrery render --axes` draws: X, Y and Z from -100 to 100 in red, green and blue,
// unlit, in the scene's depth like any other line. Each axis is many short pieces: SwiftShader
// (the software WebGL headless Chromium uses) drops a whole line that crosses the near plane
// instead of clipping it, and the camera is often inside the axes' extent.

const EXTENT = 100;
const PIECES = 1000; // per axis: 0.2 units each

function axesObject(THREE) {
    const positions = [];
    const colors = [];
    for (let axis = 0; axis < 3; ++axis) {
        const c = [0, 0, 0];
        c[axis] = 1;
        for (let i = 0; i < PIECES; ++i) {
            for (const end of [i, i + 1]) {
                const p = [0, 0, 0];
                p[axis] = -EXTENT + (2 * EXTENT * end) / PIECES;
                positions.push(...p);
                colors.push(...c);
            }
        }
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
    geometry.setAttribute('color', new THREE.Float32BufferAttribute(colors, 3));
    const material = new THREE.LineBasicMaterial({ vertexColors: true, toneMapped: false });
    const lines = new THREE.LineSegments(geometry, material);
    lines.name = 'orrery axes';
    return lines;
}

export class Axes {
    constructor(app) {
        this.app = app;
        this.object = axesObject(app.THREE);
        this.object.visible = false;
        app.scene.add(this.object);
    }

    show(on) {
        this.app.view.axes = on;
        this.refresh();
    }

    // app.view.axes is the state: the core sets it from the fragment too.
    refresh() {
        this.object.visible = !!this.app.view.axes;
    }
}
