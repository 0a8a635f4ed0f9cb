// The viewer's controls: cameras, time, look toggles, help and frame rate, wired to the app
// the core hands over (web/src/app.js) once the scene is loaded and before the first frame.
// Everything is drawn with app.THREE, the one copy of three.js in the bundle.
import { runAction } from './actions.js';
import { Axes } from './axes.js';
import { CameraRig } from './camera_rig.js';
import { element } from './dom.js';
import { applyFragment, followFragment } from './fragment_state.js';
import { FrameRate } from './frame_rate.js';
import { HelpOverlay } from './help_overlay.js';
import { KeyInput } from './key_input.js';
import { Paths } from './paths.js';
import { PointerInput } from './pointer_input.js';
import { scenePose } from './scene_pose.js';
import { injectStyle } from './style.js';
import { Timeline } from './timeline.js';
import { ViewButtons } from './view_buttons.js';

// The camera node's extras: on the scene camera, or on the glTF camera it was copied from.
function cameraExtras(app) {
    const glTFCamera = app.gltf.cameras && app.gltf.cameras[0];
    for (const camera of [app.sceneCamera, glTFCamera]) {
        const extras = camera && camera.userData && camera.userData.orrery;
        if (extras) return extras;
    }
    return {};
}

function buildBar(app, controls, run) {
    const timeline = new Timeline(app, run);
    const view = new ViewButtons(app, run, (name) => controls.rig.setName(name));
    const fps = new FrameRate();
    const bar = element('div', { className: 'orrery-bar' }, [
        timeline.element,
        view.element,
        fps.element,
    ]);
    return { bar, timeline, view, fps };
}

// The bar as wide as the canvas above it, so that the two read as one viewer.
function fitBar(bar, canvas) {
    const width = `${canvas.clientWidth}px`;
    if (bar.style.width !== width) bar.style.width = width;
}

export function installControls(app) {
    injectStyle();
    const { THREE } = app;
    const home = scenePose(THREE, app.sceneCamera, app.bounds, cameraExtras(app));
    const controls = {
        app,
        rig: new CameraRig(THREE, home),
        axes: new Axes(app),
        paths: new Paths(app),
        help: new HelpOverlay(app.canvas),
    };
    const run = (action, light) => runAction(controls, action, light);
    const { bar, timeline, view, fps } = buildBar(app, controls, run);
    app.ui.append(bar, controls.help.element);
    const keys = new KeyInput(window, (binding) => run(binding.action, binding.light));
    controls.keys = keys;
    controls.pointer = new PointerInput(app.canvas, controls.rig);
    applyFragment(controls);
    followFragment(controls);

    app.onFrame((dt) => {
        const [forward, right, upward] = keys.walkAxes();
        controls.rig.walk(dt, forward, right, upward);
        controls.rig.apply(app.camera);
        controls.axes.refresh();
        controls.paths.refresh();
        timeline.refresh();
        view.refresh(controls.rig.name, controls.help.open);
        controls.help.place();
        fitBar(bar, app.canvas);
        fps.frame(dt);
    });
    // Placed now as well, so that the camera is the fragment's whatever the core does first.
    controls.rig.apply(app.camera);
    return controls;
}
