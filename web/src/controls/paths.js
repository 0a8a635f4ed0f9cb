// The paths `orrery render --paths` draws: each animated translation's curve as a closed white
// line. The glTF keys a curve at its own points and evenly between them, so the keys of one
// period, joined, are the Catmull-Rom loop. The line hangs under the animated node's parent,
// the space the translation is in, so that it moves as the runtime's does under its parent.

// Keys as far apart as this (relative to the loop's size) are the same point: the period ends.
const SAME_POINT = 1e-5;

// The number of keys in one period: the channel repeats its period over the duration.
function periodLength(values) {
    const count = values.length / 3;
    let size = 0;
    for (let i = 1; i < count; ++i)
        size = Math.max(size, Math.hypot(values[3 * i] - values[0],
            values[3 * i + 1] - values[1], values[3 * i + 2] - values[2]));
    const tolerance = SAME_POINT * Math.max(size, 1e-9);
    for (let i = 1; i < count; ++i) {
        const d = Math.hypot(values[3 * i] - values[0], values[3 * i + 1] - values[1],
            values[3 * i + 2] - values[2]);
        if (d <= tolerance) return i;
    }
    return count;
}

function pathLine(THREE, values, material) {
    const count = periodLength(values);
    const geometry = new THREE.BufferGeometry();
    const points = new Float32Array(values.subarray ? values.subarray(0, 3 * count)
        : values.slice(0, 3 * count));
    geometry.setAttribute('position', new THREE.BufferAttribute(points, 3));
    const line = new THREE.LineLoop(geometry, material);
    line.name = 'orrery path';
    return line;
}

// The objects a track can name (GLTFLoader names each track after its node's unique name, or
// its uuid when it has none), found in one walk rather than one search per track.
function objectsByName(root) {
    const objects = new Map();
    root.traverse((o) => {
        objects.set(o.uuid, o);
        if (o.name && !objects.has(o.name)) objects.set(o.name, o);
    });
    return objects;
}

// The translation tracks of every clip with the objects they move.
function translationTracks(app) {
    const { PropertyBinding } = app.THREE;
    const objects = objectsByName(app.gltf.scene);
    const found = [];
    for (const clip of app.gltf.animations || []) {
        for (const track of clip.tracks) {
            const parsed = PropertyBinding.parseTrackName(track.name);
            if (parsed.propertyName !== 'position') continue;
            const node = objects.get(parsed.nodeName);
            if (node && node.parent) found.push({ track, node });
        }
    }
    return found;
}

export class Paths {
    constructor(app) {
        const { THREE } = app;
        this.app = app;
        this.lines = [];
        const material = new THREE.LineBasicMaterial({ color: 0xffffff, toneMapped: false });
        for (const { track, node } of translationTracks(app)) {
            const line = pathLine(THREE, track.values, material);
            line.visible = false;
            node.parent.add(line);
            this.lines.push(line);
        }
    }

    show(on) {
        this.app.view.paths = on;
        this.refresh();
    }

    // app.view.paths is the state: the core sets it from the fragment too.
    refresh() {
        const on = !!this.app.view.paths;
        if (this.lines.length && this.lines[0].visible === on) return;
        for (const line of this.lines) line.visible = on;
    }
}
