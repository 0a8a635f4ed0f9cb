// Which camera draws the frame and how input steers it, as runtime/view/viewer.cpp does:
// an orbit camera and an FPS camera that both start at the scene's view, C/Tab switching
// between them without a jump, R putting both back. Until the orbit camera is first moved the
// frame is drawn from the scene's own camera exactly (the `scene` camera), so that the
// page's first frame is `orrery render`'s to the last bit of the matrix.
import { FpsCamera } from './fps_camera.js';
import { OrbitCamera } from './orbit_camera.js';

export const MOUSE_RADIANS_PER_PIXEL = 0.005;

export class CameraRig {
    constructor(THREE, home) {
        this.THREE = THREE;
        this.home = home;
        this.mode = 'orbit';
        this.reset();
    }

    reset() {
        this.orbit = new OrbitCamera(this.THREE, this.home);
        this.fps = new FpsCamera(this.THREE, this.home);
        this.atHome = true;
        this.orbitChosen = false;
        // A walking speed that crosses the view distance in about five seconds.
        this.speed = Math.max(this.home.position.distanceTo(this.home.target) / 5, 0.1);
    }

    // `scene`, `orbit` or `fps`, as the URL fragment's camera= names them.
    get name() {
        if (this.mode === 'fps') return 'fps';
        return this.atHome && !this.orbitChosen ? 'scene' : 'orbit';
    }

    // Starts the named camera at the scene's view.
    setName(name) {
        this.reset();
        this.mode = name === 'fps' ? 'fps' : 'orbit';
        this.orbitChosen = name === 'orbit';
    }

    // The new camera starts where the old one is.
    switchMode() {
        if (this.mode === 'fps') {
            // Orbit what the FPS camera looks at, as far ahead as the orbit camera last was.
            const position = this.fps.position.clone();
            const ahead = this.fps.forward().multiplyScalar(this.orbit.distance);
            const target = position.clone().add(ahead);
            this.orbit = new OrbitCamera(this.THREE, { position, target, up: this.fps.up });
            this.mode = 'orbit';
        } else {
            this.fps = new FpsCamera(this.THREE, this.orbit.pose());
            this.mode = 'fps';
        }
        this.atHome = false;
    }

    // A drag by (dx, dy) pixels: looks around (FPS) or orbits.
    drag(dx, dy) {
        const yaw = dx * MOUSE_RADIANS_PER_PIXEL;
        const pitch = dy * MOUSE_RADIANS_PER_PIXEL;
        this.atHome = false;
        if (this.mode === 'fps') this.fps.turn(-yaw, -pitch);
        else this.orbit.orbit(-yaw, pitch);
    }

    // Wheel steps (positive: towards the scene): zooms the orbit, or walks faster.
    wheel(steps) {
        if (steps === 0) return;
        this.atHome = false;
        if (this.mode === 'orbit') this.orbit.zoom(steps);
        else this.speed *= steps > 0 ? 1.25 : 0.8;
    }

    // A pinch by `ratio` (the fingers' distance now over before): zooms, or walks.
    pinch(ratio) {
        if (!(ratio > 0)) return;
        this.atHome = false;
        if (this.mode === 'orbit') this.orbit.zoom(Math.log(ratio) / -Math.log(0.9));
        else this.fps.move(Math.log(ratio) * this.speed, 0, 0);
    }

    // A pan by (dx, dy) pixels on a view `height` pixels tall.
    pan(dx, dy, height) {
        const right = -dx / Math.max(height, 1);
        const upward = dy / Math.max(height, 1);
        this.atHome = false;
        if (this.mode === 'orbit') this.orbit.pan(right, upward);
        // As far as the orbit camera would go at the walking distance (five seconds' walk).
        else this.fps.move(0, right * this.speed * 5, upward * this.speed * 5);
    }

    // The + and - keys: the orbit camera a step closer or further, the walk faster or slower.
    faster() {
        if (this.mode === 'orbit') this.wheel(1);
        this.speed *= 1.5;
    }

    slower() {
        if (this.mode === 'orbit') this.wheel(-1);
        this.speed /= 1.5;
    }

    // Held keys as -1, 0 or 1 along forward, right and up, for `dt` seconds.
    walk(dt, forward, right, upward) {
        if (this.mode !== 'fps' || (!forward && !right && !upward)) return;
        const step = this.speed * dt;
        this.fps.move(step * forward, step * right, step * upward);
    }

    // Places `camera` (one without a parent) where the current camera is.
    apply(camera) {
        if (this.mode === 'orbit' && this.atHome) {
            camera.position.copy(this.home.position);
            camera.quaternion.copy(this.home.rotation);
        } else {
            const pose = this.mode === 'fps' ? this.fps.pose() : this.orbit.pose();
            camera.position.copy(pose.position);
            camera.up.copy(pose.up);
            camera.lookAt(pose.target);
        }
        camera.updateMatrixWorld(true);
    }
}
