// What each key and button does to the app: the look toggles go through the core's setters,
// the clock is changed in place (the core's loop reads it every frame), the rest is ours.

function toggleLook(app, name, setter) {
    const on = !app.view[name];
    setter.call(app, on);
    app.view[name] = on;
}

function toggleLight(app, index) {
    const lights = app.view.lights || [];
    if (index >= lights.length) return;
    const on = !lights[index];
    app.setLight(index, on);
    lights[index] = on;
}

// `controls` is index.js's: { app, rig, axes, paths, help }.
export function runAction(controls, action, light) {
    const { app, rig } = controls;
    const clock = app.clock;
    const handlers = {
        help: () => controls.help.toggle(),
        closeHelp: () => controls.help.show(false),
        switchCamera: () => rig.switchMode(),
        resetCamera: () => rig.reset(),
        cameraFaster: () => rig.faster(),
        cameraSlower: () => rig.slower(),
        wireframe: () => toggleLook(app, 'wireframe', app.setWireframe),
        lighting: () => toggleLook(app, 'lighting', app.setLighting),
        shading: () => toggleLook(app, 'perVertex', app.setPerVertex),
        light: () => toggleLight(app, light),
        axes: () => controls.axes.show(!app.view.axes),
        paths: () => controls.paths.show(!app.view.paths),
        pause: () => (clock.paused = !clock.paused),
        timeFaster: () => (clock.speed *= 2),
        timeSlower: () => (clock.speed /= 2),
        reverse: () => (clock.reverse = !clock.reverse),
        timeReset: () => (clock.time = 0),
    };
    const handler = handlers[action];
    if (!handler) return false;
    handler();
    return true;
}
