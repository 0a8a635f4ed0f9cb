// The keys, as `orrery view` binds them (runtime/view/viewer_controls.cpp), with the help
// overlay's lines. Keys are matched by the character they type (so Z is Z on any layout),
// falling back to the physical key where the layout types something else (Shift+1 on AZERTY).
// What the page cannot do (normals, the inspector, screenshots, vsync, quitting) is left out.

export const KEY_BINDINGS = [
    { keys: ['F1', 'h'], action: 'help', label: 'F1, H', help: 'help overlay' },
    { keys: ['c', 'Tab'], action: 'switchCamera', label: 'C, Tab', help: 'orbit / FPS camera' },
    { keys: ['r'], action: 'resetCamera', label: 'R', help: "reset the camera to the scene's" },
    { keys: ['+', '='], action: 'cameraFaster', label: '+ / -', help: 'camera speed up / down' },
    { keys: ['-', '_'], action: 'cameraSlower' },
    { keys: ['z'], action: 'wireframe', label: 'Z', help: 'wireframe / filled' },
    { keys: ['x'], action: 'axes', label: 'X', help: 'axes' },
    { keys: ['k'], action: 'paths', label: 'K', help: 'Catmull-Rom paths' },
    { keys: ['l'], action: 'lighting', label: 'L', help: 'lighting on / off' },
    ...[1, 2, 3, 4, 5, 6, 7, 8].map((n) => ({
        keys: [String(n)],
        action: 'light',
        light: n - 1,
        label: n === 1 ? '1 .. 8' : undefined,
        help: n === 1 ? 'light 1 .. 8 on / off' : undefined,
    })),
    { keys: ['g'], action: 'shading', label: 'G', help: 'shading per vertex / per fragment' },
    { keys: ['p'], action: 'pause', label: 'P', help: 'pause / resume' },
    { keys: ['.'], action: 'timeFaster', label: '. / ,', help: 'time x2 / /2' },
    { keys: [','], action: 'timeSlower' },
    { keys: ['b'], action: 'reverse', label: 'B', help: 'run time backwards / forwards' },
    { keys: ['t'], action: 'timeReset', label: 'T', help: 'time back to 0' },
    { keys: ['Escape'], action: 'closeHelp', label: 'Esc', help: 'close this help' },
];

// The character a physical key types on a US layout, for the fallback.
function keyOfCode(code) {
    if (/^Key[A-Z]$/.test(code)) return code.slice(3).toLowerCase();
    if (/^(Digit|Numpad)[0-9]$/.test(code)) return code.slice(-1);
    const named = {
        Equal: '=',
        Minus: '-',
        NumpadAdd: '+',
        NumpadSubtract: '-',
        Period: '.',
        Comma: ',',
    };
    return named[code];
}

function bindingOf(key) {
    return KEY_BINDINGS.find((b) => b.keys.includes(key));
}

// The binding for a keydown event, or undefined.
export function bindingForEvent(event) {
    const key = event.key && event.key.length === 1 ? event.key.toLowerCase() : event.key;
    return bindingOf(key) || bindingOf(keyOfCode(event.code));
}

// The help overlay's key lines: [label, what] for each binding that has them.
export function keyHelpLines() {
    return KEY_BINDINGS.filter((b) => b.label).map((b) => [b.label, b.help]);
}
