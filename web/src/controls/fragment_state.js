// The parts of the URL fragment the controls own: camera=, axes, paths and help. The core
// parses the fragment (app.fragment) and applies time, pause, speed, size and wireframe; a
// link sets the whole view, so what the fragment leaves out is off (the scene's camera).

export function applyFragment(controls) {
    const { app, rig } = controls;
    const f = app.fragment || {};
    rig.setName(f.camera);
    controls.axes.show(!!f.axes);
    controls.paths.show(!!f.paths);
    controls.help.show(!!f.help);
}

// Re-applied on hashchange, after the core's own listener has parsed the new fragment.
export function followFragment(controls) {
    window.addEventListener('hashchange', () => setTimeout(() => applyFragment(controls), 0));
}
