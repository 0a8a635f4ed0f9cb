// The scene's camera as a pose (position, lookAt point, up vector), the view both interactive
// cameras start from. glTF keeps only the camera's placement, so the lookAt point and the up
// vector are read from the camera's extras when the export wrote them, and otherwise inferred:
// the up vector that gluLookAt was given lies in the plane of the camera's view and up
// directions, and is almost always a world axis; the lookAt point lies on the view ray.

const AXES = [
    [0, 1, 0],
    [0, 0, 1],
    [1, 0, 0],
    [0, -1, 0],
    [0, 0, -1],
    [-1, 0, 0],
];

function vectorOf(THREE, value) {
    if (!Array.isArray(value) || value.length !== 3) return null;
    const v = new THREE.Vector3().fromArray(value);
    return v.toArray().every(Number.isFinite) ? v : null;
}

// The world axis in the camera's vertical plane on the up side, else the camera's own up.
function inferUp(THREE, side, cameraUp) {
    for (const a of AXES) {
        const axis = new THREE.Vector3().fromArray(a);
        if (Math.abs(axis.dot(side)) < 1e-4 && axis.dot(cameraUp) > 1e-4) return axis;
    }
    return cameraUp.clone();
}

// How far ahead `point` is along the view ray, where the ray passes through it (to rounding).
function throughPoint(THREE, position, forward, point) {
    const to = point.clone().sub(position);
    const along = to.dot(forward);
    const off = to.addScaledVector(forward, -along).length();
    return along > 1e-3 && off <= 1e-4 * along ? along : null;
}

// How far ahead the lookAt point is: at the origin where the camera looks through it (most
// scenes look at it), else where the view ray passes closest to the scene's centre.
function inferDistance(THREE, position, forward, bounds) {
    const origin = throughPoint(THREE, position, forward, new THREE.Vector3());
    if (origin !== null) return origin;
    if (!bounds || bounds.isEmpty()) return 5;
    const centre = bounds.getCenter(new THREE.Vector3());
    const along = centre.sub(position).dot(forward);
    if (along > 1e-3) return along;
    return Math.max(bounds.getSize(new THREE.Vector3()).length() / 2, 1e-3);
}

// `extras` is the camera node's extras.orrery, if any.
export function scenePose(THREE, sceneCamera, bounds, extras = {}) {
    sceneCamera.updateMatrixWorld(true);
    const position = sceneCamera.getWorldPosition(new THREE.Vector3());
    const rotation = sceneCamera.getWorldQuaternion(new THREE.Quaternion());
    const forward = new THREE.Vector3(0, 0, -1).applyQuaternion(rotation);
    const cameraUp = new THREE.Vector3(0, 1, 0).applyQuaternion(rotation);
    const side = new THREE.Vector3(1, 0, 0).applyQuaternion(rotation);
    const up = vectorOf(THREE, extras.up) || inferUp(THREE, side, cameraUp);
    const target =
        vectorOf(THREE, extras.look_at) ||
        position.clone().addScaledVector(forward, inferDistance(THREE, position, forward, bounds));
    return { position, target, up, rotation };
}
