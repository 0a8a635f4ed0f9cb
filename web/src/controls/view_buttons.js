// The bar's view controls, for a mouse or a phone without the keys: the camera, axes,
// wireframe, paths and the help overlay. Like the timeline, they show the state every frame.
import { button, element, setPressed } from './dom.js';

const CAMERAS = [
    ['scene', 'Scene'],
    ['orbit', 'Orbit'],
    ['fps', 'FPS'],
];

export class ViewButtons {
    // `run(action)` does a key's action; `setCamera(name)` starts the named camera.
    constructor(app, run, setCamera) {
        this.app = app;
        this.camera = element(
            'select',
            { id: 'orrery-camera', title: 'camera (C, Tab: orbit / FPS; R: reset)' },
            CAMERAS.map(([value, text]) => element('option', { value, textContent: text })),
        );
        this.camera.addEventListener('change', () => {
            setCamera(this.camera.value);
            this.camera.blur();
        });
        this.toggles = {
            axes: button('orrery-axes', 'Axes', 'axes (X)', () => run('axes')),
            wireframe: button('orrery-wireframe', 'Wireframe', 'wireframe (Z)', () =>
                run('wireframe'),
            ),
            paths: button('orrery-paths', 'Paths', 'paths (K)', () => run('paths')),
        };
        this.help = button('orrery-help-button', '?', 'help (F1, H)', () => run('help'));
        this.element = element('span', { className: 'orrery-group orrery-view' }, [
            this.camera,
            ...Object.values(this.toggles),
            this.help,
        ]);
    }

    // `cameraName` is the rig's; `helpOpen` the overlay's.
    refresh(cameraName, helpOpen) {
        if (this.camera.value !== cameraName && document.activeElement !== this.camera)
            this.camera.value = cameraName;
        for (const [name, b] of Object.entries(this.toggles)) setPressed(b, !!this.app.view[name]);
        setPressed(this.help, helpOpen);
    }
}
