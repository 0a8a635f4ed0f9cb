// The controls' look, injected once: a compact bar that wraps on a phone, and the help
// overlay. System fonts only: the page fetches nothing.

const CSS = `
.orrery-bar { display: flex; flex-wrap: wrap; align-items: center; justify-content: center;
  gap: 4px 12px; box-sizing: border-box; min-width: min(100vw, 320px); padding: 4px 6px; font: 13px system-ui, sans-serif; color: #ddd; background: #1b1b1f; }
.orrery-group { display: inline-flex; flex-wrap: wrap; align-items: center; justify-content: center;
  gap: 4px; }
.orrery-bar button, .orrery-bar select { font: inherit; color: inherit; background: #2c2c33;
  border: 1px solid #444; border-radius: 3px; padding: 3px 8px; min-height: 28px; }
.orrery-bar button[aria-pressed="true"] { background: #3d5a80; border-color: #6d8fc0; }
.orrery-timeline { flex: 1 1 auto; }
.orrery-bar input[type="range"] { flex: 1 1 120px; min-width: 60px; max-width: 360px; }
.orrery-readout { font-variant-numeric: tabular-nums; white-space: pre; }
#orrery-help { position: fixed; box-sizing: border-box; overflow: auto; z-index: 10;
  margin: 0; padding: 12px 16px; font: 13px system-ui, sans-serif; color: #eee;
  background: rgba(10, 10, 14, 0.86); cursor: pointer; }
#orrery-help[hidden] { display: none; }
#orrery-help h2 { margin: 0 0 8px; font-size: 15px; }
#orrery-help table { border-collapse: collapse; margin-bottom: 8px; }
#orrery-help th { text-align: left; padding: 1px 12px 1px 0; white-space: nowrap;
  font-family: ui-monospace, monospace; font-weight: normal; color: #9cf; }
#orrery-help td { padding: 1px 0; }
`;

export function injectStyle() {
    if (document.getElementById('orrery-controls-style')) return;
    const style = document.createElement('style');
    style.id = 'orrery-controls-style';
    style.textContent = CSS;
    document.head.append(style);
}
