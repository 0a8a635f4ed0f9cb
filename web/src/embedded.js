// The scene's data the page carries in its own <script> elements (nothing is fetched): the
// glb (base64, or gzip+base64 decoded with the browser's DecompressionStream), the sky's six
// PNG faces and the scene's window size (runtime/export/html_page.cpp writes them).

function base64Bytes(text) {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

async function gunzip(bytes) {
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('gzip'));
  return new Response(stream).arrayBuffer();
}

// The glb as an ArrayBuffer.
export async function readGlb(doc) {
  const element = doc.getElementById('orrery-glb');
  const bytes = base64Bytes(element.textContent.trim());
  const encoding = element.dataset.encoding;
  if (encoding === 'gzip+base64') return gunzip(bytes);
  if (encoding === 'base64') return bytes.buffer;
  throw new Error(`orrery-glb: unknown data-encoding "${encoding}"`);
}

export function readJson(doc, id) {
  const element = doc.getElementById(id);
  return element ? JSON.parse(element.textContent) : null;
}

// The six faces as ImageBitmaps, decoded exactly (no colour conversion, no premultiplying).
export function readSkyFaces(sky) {
  if (!sky || !sky.faces) return Promise.resolve(null);
  const options = { premultiplyAlpha: 'none', colorSpaceConversion: 'none' };
  return Promise.all(
    sky.faces.map((face) =>
      createImageBitmap(new Blob([base64Bytes(face)], { type: 'image/png' }), options),
    ),
  );
}
