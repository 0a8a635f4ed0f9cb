// Circles a target: drag to orbit, wheel or pinch to zoom (OrbitCamera in
// runtime/view/camera.cpp), plus a pan for two fingers and the right mouse button.
import { anglesOf, clampPitch, direction, safeDirection } from './camera_frame.js';

export class OrbitCamera {
    constructor(THREE, pose) {
        this.THREE = THREE;
        this.target = pose.target.clone();
        this.up = pose.up.clone().normalize();
        this.distance = Math.max(pose.position.distanceTo(pose.target), 1e-3);
        const angles = anglesOf(THREE, this.up, safeDirection(THREE, pose.target, pose.position));
        this.yaw = angles.yaw;
        this.pitch = angles.pitch;
    }

    orbit(yawDelta, pitchDelta) {
        this.yaw += yawDelta;
        this.pitch = clampPitch(this.pitch + pitchDelta);
    }

    // Positive steps move closer; each step is 10% of the distance.
    zoom(steps) {
        this.distance = Math.max(this.distance * Math.pow(0.9, steps), 1e-3);
    }

    // Moves the target across the view by fractions of the distance (right, up on screen).
    pan(right, upward) {
        const pose = this.pose();
        const forward = pose.target.clone().sub(pose.position).normalize();
        const side = forward.clone().cross(this.up).normalize();
        const screenUp = side.clone().cross(forward);
        this.target.addScaledVector(side, right * this.distance);
        this.target.addScaledVector(screenUp, upward * this.distance);
    }

    pose() {
        const offset = direction(this.THREE, this.up, this.yaw, this.pitch);
        return {
            position: this.target.clone().addScaledVector(offset, this.distance),
            target: this.target.clone(),
            up: this.up.clone(),
        };
    }
}
