// Walks: moves along where it looks, turns with the mouse (FpsCamera in
// runtime/view/camera.cpp).
import { anglesOf, clampPitch, direction, safeDirection } from './camera_frame.js';

export class FpsCamera {
    constructor(THREE, pose) {
        this.THREE = THREE;
        this.position = pose.position.clone();
        this.up = pose.up.clone().normalize();
        const angles = anglesOf(THREE, this.up, safeDirection(THREE, pose.position, pose.target));
        this.yaw = angles.yaw;
        this.pitch = angles.pitch;
    }

    forward() {
        return direction(this.THREE, this.up, this.yaw, this.pitch);
    }

    // Moves by `forward`, `right` and `upward` units in the camera's frame (up is world up).
    move(forwardAmount, rightAmount, upwardAmount) {
        const f = this.forward();
        const right = f.clone().cross(this.up).normalize();
        this.position.addScaledVector(f, forwardAmount);
        this.position.addScaledVector(right, rightAmount);
        this.position.addScaledVector(this.up, upwardAmount);
    }

    turn(yawDelta, pitchDelta) {
        this.yaw += yawDelta;
        this.pitch = clampPitch(this.pitch + pitchDelta);
    }

    pose() {
        return {
            position: this.position.clone(),
            target: this.position.clone().add(this.forward()),
            up: this.up.clone(),
        };
    }
}
