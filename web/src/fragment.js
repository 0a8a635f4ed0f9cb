// The URL fragment that sets the page's state, e.g. #t=8&paused&size=800x600
// (docs/web-page.md lists the keys).

const CAMERAS = ['scene', 'orbit', 'fps'];

function number(text) {
  const value = Number(text);
  return text !== undefined && text !== '' && Number.isFinite(value) ? value : undefined;
}

function size(text) {
  const match = /^(\d{1,5})[xX](\d{1,5})$/.exec(text || '');
  if (!match) return undefined;
  const width = Number(match[1]);
  const height = Number(match[2]);
  return width >= 1 && height >= 1 ? { width, height } : undefined;
}

// { t, paused, size, speed, camera, wireframe, axes, paths, help }: undefined or false for
// what the fragment does not say.
export function parseFragment(hash) {
  const fields = new Map();
  for (const part of hash.replace(/^#/, '').split('&')) {
    if (!part) continue;
    const eq = part.indexOf('=');
    const key = decodeURIComponent(eq < 0 ? part : part.slice(0, eq));
    fields.set(key, eq < 0 ? '' : decodeURIComponent(part.slice(eq + 1)));
  }
  const flag = (key) => fields.has(key) && fields.get(key) !== '0' && fields.get(key) !== 'false';
  const camera = fields.get('camera');
  return {
    t: number(fields.get('t')),
    paused: flag('paused'),
    size: size(fields.get('size')),
    speed: number(fields.get('speed')),
    camera: CAMERAS.includes(camera) ? camera : undefined,
    wireframe: flag('wireframe'),
    axes: flag('axes'),
    paths: flag('paths'),
    help: flag('help'),
  };
}
