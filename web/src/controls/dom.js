// Small helpers for the controls' DOM: elements made in one call, and writes that touch the
// DOM only when the value changes (the bar is refreshed every frame).

export function element(tag, props = {}, children = []) {
    const e = document.createElement(tag);
    for (const [key, value] of Object.entries(props)) {
        if (key === 'dataset' || key === 'style') Object.assign(e[key], value);
        else if (key.startsWith('aria-') || key === 'role') e.setAttribute(key, value);
        else e[key] = value;
    }
    for (const child of children) e.append(child);
    return e;
}

// A button that runs `onClick` and then gives the focus back, so that the next key press
// (Space in the FPS camera above all) goes to the viewer, not to the button again.
export function button(id, text, title, onClick) {
    const b = element('button', { id, type: 'button', textContent: text, title });
    b.addEventListener('click', () => {
        onClick();
        b.blur();
    });
    return b;
}

export function setText(e, text) {
    if (e.textContent !== text) e.textContent = text;
}

export function setPressed(e, on) {
    const value = on ? 'true' : 'false';
    if (e.getAttribute('aria-pressed') !== value) e.setAttribute('aria-pressed', value);
}
