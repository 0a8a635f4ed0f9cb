// The angles both interactive cameras are steered by, as runtime/view/camera.cpp measures
// them: yaw about the scene's up vector and pitch above the plane across it, so that the page
// turns exactly as `orrery view` does and never rolls.

// Pitch stays this far from straight up or down, where yaw would lose its meaning.
export const PITCH_LIMIT = 1.55;

export function clampPitch(pitch) {
    return Math.min(Math.max(pitch, -PITCH_LIMIT), PITCH_LIMIT);
}

// The rotation from the Y-up frame the angles are measured in to the scene's frame.
function frameOf(THREE, up) {
    const to = up.clone().normalize();
    return new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(0, 1, 0), to);
}

export function direction(THREE, up, yaw, pitch) {
    const local = new THREE.Vector3(
        Math.cos(pitch) * Math.sin(yaw),
        Math.sin(pitch),
        Math.cos(pitch) * Math.cos(yaw),
    );
    return local.applyQuaternion(frameOf(THREE, up));
}

export function anglesOf(THREE, up, dir) {
    const local = dir.clone().normalize().applyQuaternion(frameOf(THREE, up).invert());
    // atan2 keeps its precision near the poles, where asin loses it.
    return {
        yaw: Math.atan2(local.x, local.z),
        pitch: Math.atan2(local.y, Math.hypot(local.x, local.z)),
    };
}

export function safeDirection(THREE, from, to) {
    const d = to.clone().sub(from);
    return d.length() > 1e-6 ? d.normalize() : new THREE.Vector3(0, 0, -1);
}
