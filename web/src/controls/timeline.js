// The time controls in the bar: play / pause, backwards, the time slider (0 .. the
// animation's duration: it follows the clock and scrubs it) and the speed. They read the clock
// every frame, so they show what the keys and the URL fragment did too.
import { button, element, setPressed, setText } from './dom.js';

const SPEEDS = [0.25, 0.5, 1, 2, 4, 8];
const FRACTIONS = { 0.25: '¼', 0.5: '½' };

function speedLabel(speed) {
    return '×' + (FRACTIONS[speed] || String(Number(speed.toPrecision(4))));
}

function wrap(time, duration) {
    if (!(duration > 0)) return 0;
    return ((time % duration) + duration) % duration;
}

export class Timeline {
    constructor(app, run) {
        this.clock = app.clock;
        this.scrubbing = false;
        this.play = button('orrery-play', '', 'pause / resume (P)', () => run('pause'));
        this.reverse = button('orrery-reverse', 'Reverse', 'run time backwards (B)', () =>
            run('reverse'),
        );
        this.slider = this.makeSlider();
        this.readout = element('span', { id: 'orrery-clock', className: 'orrery-readout' });
        this.speed = element('select', { id: 'orrery-speed', title: 'time speed (. and ,)' });
        this.speed.addEventListener('change', () => {
            this.clock.speed = Number(this.speed.value);
            this.speed.blur();
        });
        this.element = element('span', { className: 'orrery-group orrery-timeline' }, [
            this.play,
            this.reverse,
            this.slider,
            this.readout,
            this.speed,
        ]);
        this.refresh();
    }

    makeSlider() {
        const duration = Math.max(this.clock.duration || 0, 0);
        const slider = element('input', {
            id: 'orrery-time',
            type: 'range',
            min: '0',
            max: String(duration),
            step: 'any',
            disabled: !(duration > 0),
            title: 'time (T: back to 0)',
            'aria-label': 'time in seconds',
        });
        slider.addEventListener('input', () => (this.clock.time = Number(slider.value)));
        slider.addEventListener('pointerdown', () => (this.scrubbing = true));
        // After a drag the keys go back to the viewer; after an arrow key the slider keeps them.
        slider.addEventListener('pointerup', () => {
            this.scrubbing = false;
            slider.blur();
        });
        slider.addEventListener('change', () => (this.scrubbing = false));
        return slider;
    }

    // The speed list, with the clock's own speed added where it is not one of them.
    speedOptions(speed) {
        const values = SPEEDS.includes(speed) ? SPEEDS : [...SPEEDS, speed].sort((a, b) => a - b);
        const key = values.join(' ');
        if (this.speed.dataset.values === key) return;
        this.speed.dataset.values = key;
        const option = (v) => element('option', { value: String(v), textContent: speedLabel(v) });
        this.speed.replaceChildren(...values.map(option));
    }

    refresh() {
        const { clock } = this;
        setText(this.play, clock.paused ? 'Play' : 'Pause');
        setPressed(this.play, !clock.paused);
        setPressed(this.reverse, !!clock.reverse);
        const shown = wrap(clock.time, clock.duration);
        const slider = this.slider;
        if (!this.scrubbing && Number(slider.value) !== shown) slider.value = String(shown);
        setText(this.readout, `${shown.toFixed(2)} / ${(clock.duration || 0).toFixed(2)} s`);
        this.speedOptions(clock.speed);
        if (this.speed.value !== String(clock.speed)) this.speed.value = String(clock.speed);
    }
}
