// The scene's lights as the runtime's shader takes them (runtime/gl/scene_buffers.cpp
// upload_lights): GL's colours and attenuation from each KHR_lights_punctual light's
// extras.orrery, positions and axes turned into eye space every frame.
import { Matrix4, Vector3, Vector4 } from 'three';
import { MAX_LIGHTS } from './shaders.js';

// The uniforms every material shares; the values are updated in place.
export function lightUniforms() {
  const list = (make) => ({ value: Array.from({ length: MAX_LIGHTS }, make) });
  return {
    u_lightPosition: list(() => new Vector4()),
    u_lightSpot: list(() => new Vector4(0, 0, 0, -2)),
    u_lightDiffuse: list(() => new Vector3()),
    u_lightSpecular: list(() => new Vector3()),
    u_lightAmbient: list(() => new Vector3()),
    u_lightAttenuation: list(() => new Vector4()),
    u_lightFalloff: list(() => new Vector4()),
    u_lightCount: { value: 0 },
    u_lighting: { value: true },
  };
}

function lightIndex(light, fallback) {
  // GLTFLoader names it after the glTF light ("light N"), spaces made underscores.
  const match = /^light[ _](\d+)/.exec(light.name || '');
  return match ? Number(match[1]) : fallback;
}

const cosDegrees = (degrees) => Math.cos((degrees * Math.PI) / 180);

// A spot's cone and falloff as upload_lights makes them: the outer cone's cosine (the cutoff's
// without a soft edge), and GL's exponent, the cutoff's cosine, whether the edge is soft and
// whether either applies. The export writes spot_exponent and outer_cutoff_degrees only where
// a light has them.
function spotCone(gl) {
  const exponent = gl.spot_exponent ?? 0;
  const cosCutoff = cosDegrees(gl.cutoff_degrees);
  const cosEdge = cosDegrees(gl.outer_cutoff_degrees ?? gl.cutoff_degrees);
  const soft = cosEdge < cosCutoff;
  return {
    cosCutoff: soft ? cosEdge : cosCutoff,
    falloff: new Vector4(exponent, cosCutoff, soft ? 1 : 0, soft || exponent !== 0 ? 1 : 0),
  };
}

// The three.js lights GLTFLoader made, in the blob's order, each with its GL parameters.
export function sceneLights(root) {
  const found = [];
  root.traverse((object) => {
    if (object.isLight && object.userData.orrery) found.push(object);
  });
  return found
    .map((light, k) => ({ light, index: lightIndex(light, k) }))
    .sort((a, b) => a.index - b.index)
    .map(({ light }) => {
      const gl = light.userData.orrery;
      const [kc, kl, kq] = gl.attenuation;
      return {
        object: light,
        type: light.isDirectionalLight ? 'directional' : light.isSpotLight ? 'spot' : 'point',
        diffuse: new Vector3(...gl.diffuse),
        specular: new Vector3(...gl.specular),
        ambient: new Vector3(...gl.ambient),
        // GL's default (1, 0, 0) skips the division, as the runtime does.
        attenuation: new Vector4(kc, kl, kq, kc === 1 && kl === 0 && kq === 0 ? 0 : 1),
        ...spotCone(gl),
      };
    });
}

const toEye = new Matrix4();
const axis = new Vector3();
const NONE = new Vector4(0, 0, 0, 0); // no attenuation, no spot falloff

// Writes the enabled lights into `uniforms` as seen from `camera` (matrices up to date).
export function updateLights(uniforms, lights, enabled, camera) {
  let count = 0;
  lights.forEach((l, i) => {
    if (enabled[i] === false || count >= MAX_LIGHTS) return;
    const k = count++;
    toEye.multiplyMatrices(camera.matrixWorldInverse, l.object.matrixWorld);
    // glTF lights shine along their node's -Z; a directional light's +Z points towards it.
    axis.set(0, 0, l.type === 'directional' ? 1 : -1).transformDirection(toEye);
    const position = uniforms.u_lightPosition.value[k];
    if (l.type === 'directional') {
      position.set(axis.x, axis.y, axis.z, 0);
      uniforms.u_lightSpot.value[k].set(0, 0, 0, -2);
      uniforms.u_lightFalloff.value[k].copy(NONE);
    } else {
      position.set(0, 0, 0, 1).applyMatrix4(toEye);
      uniforms.u_lightSpot.value[k].set(axis.x, axis.y, axis.z, l.type === 'spot' ? l.cosCutoff : -2);
      uniforms.u_lightFalloff.value[k].copy(l.type === 'spot' ? l.falloff : NONE);
    }
    uniforms.u_lightDiffuse.value[k].copy(l.diffuse);
    uniforms.u_lightSpecular.value[k].copy(l.specular);
    uniforms.u_lightAmbient.value[k].copy(l.ambient);
    uniforms.u_lightAttenuation.value[k].copy(l.type === 'directional' ? NONE : l.attenuation);
  });
  uniforms.u_lightCount.value = count;
}
