// The fixed-function look: every material GLTFLoader made is replaced by a ShaderMaterial that
// runs the runtime's lighting equation (shaders.js) with the exact GL colours glTF's
// extras.orrery carries; scenes without lights draw their unlit colour as edges.
import { BackSide, Color, FrontSide, NoColorSpace, ShaderMaterial, Vector3, Vector4 } from 'three';
import { edgeGeometry } from './edges.js';
import { fragmentShader, vertexShader } from './shaders.js';

function rgb(values, fallback) {
  return values ? new Vector3(values[0], values[1], values[2]) : fallback;
}

function fixedFunction(source, shared) {
  const gl = source.userData.orrery || {};
  const base = source.color || new Color(1, 1, 1);
  const diffuse = gl.diffuse || [base.r, base.g, base.b, 1];
  const map = source.map || null;
  if (map) {
    map.colorSpace = NoColorSpace; // the texels as stored: GL samples them without conversion
    map.needsUpdate = true;
  }
  return new ShaderMaterial({
    name: source.name,
    vertexShader,
    fragmentShader,
    side: FrontSide,
    uniforms: {
      ...shared,
      u_diffuse: { value: new Vector4(diffuse[0], diffuse[1], diffuse[2], diffuse[3]) },
      u_ambient: { value: rgb(gl.ambient, new Vector3(0.2, 0.2, 0.2)) },
      u_specular: { value: rgb(gl.specular, new Vector3()) },
      u_emissive: { value: rgb(gl.emissive, new Vector3()) },
      u_shininess: { value: gl.shininess || 0 },
      u_color: { value: rgb(gl.color, new Vector3(base.r, base.g, base.b)) },
      u_texture: { value: map },
    },
    defines: {},
    userData: { textured: Boolean(map) },
  });
}

// Sets each material's defines for the look now asked for.
function applyDefines(material, look) {
  const defines = {};
  if (look.lit) defines.LIT = '';
  if (look.perVertex) defines.PER_VERTEX = '';
  if (look.edges) defines.EDGES = '';
  if (material.userData.textured && look.lit) defines.TEXTURED = '';
  material.defines = defines;
  material.wireframe = look.edges;
  material.needsUpdate = true;
}

// Rebuilds the scene's materials; returns the look's switches.
export function installLook(root, shared, lit) {
  const meshes = [];
  const made = new Map();
  root.updateMatrixWorld(true);
  root.traverse((object) => {
    if (!object.isMesh) return;
    // The runtime culls clockwise triangles whatever the model's matrix; three.js turns its
    // front face round for a mirrored model, which BackSide turns back.
    const mirrored = object.matrixWorld.determinant() < 0;
    const key = `${object.material.uuid}${mirrored ? ' mirrored' : ''}`;
    if (!made.has(key)) {
      const material = fixedFunction(object.material, shared);
      material.side = mirrored ? BackSide : FrontSide;
      made.set(key, material);
    }
    object.material = made.get(key);
    meshes.push({ mesh: object, filled: object.geometry });
  });
  const materials = [...made.values()];
  // The course's look: lit scenes filled, scenes without lights as edges.
  const look = { lit, perVertex: true, edges: !lit };
  const apply = () => {
    for (const m of meshes) m.mesh.geometry = look.edges ? edgeGeometry(m.filled) : m.filled;
    for (const material of materials) applyDefines(material, look);
  };
  apply();
  return {
    look,
    setEdges(on) {
      look.edges = Boolean(on);
      apply();
    },
    setPerVertex(on) {
      look.perVertex = Boolean(on);
      apply();
    },
    setLighting(on) {
      shared.u_lighting.value = Boolean(on);
    },
  };
}
