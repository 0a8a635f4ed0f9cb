// The runtime's fixed-function look as GLSL for three.js's ShaderMaterial: the lighting
// equation of runtime/gl/shaders.cpp (`shade`), term for term and in the same order, per vertex
// (PER_VERTEX, as `orrery render` and the course) or per fragment. LIT off: the scene has no
// lights and draws the material's unlit colour. EDGES: the triangles' edges as GL lines (the
// material's `wireframe`, on geometry where each vertex knows its triangle: edges.js), those of
// back-facing triangles dropped in the vertex shader, as glPolygonMode(GL_LINE) with back faces
// culled draws them.

export const MAX_LIGHTS = 8;

const common = /* glsl */ `
uniform vec4 u_lightPosition[${MAX_LIGHTS}];    // eye space; w = 0: towards the light
uniform vec4 u_lightSpot[${MAX_LIGHTS}];        // eye-space axis, w = cos(outer cutoff); <= -1: none
uniform vec3 u_lightDiffuse[${MAX_LIGHTS}];
uniform vec3 u_lightSpecular[${MAX_LIGHTS}];
uniform vec3 u_lightAmbient[${MAX_LIGHTS}];
uniform vec4 u_lightAttenuation[${MAX_LIGHTS}]; // constant, linear, quadratic; w = 0: none
uniform vec4 u_lightFalloff[${MAX_LIGHTS}];     // exponent, cos(cutoff), z = 1: soft edge; w = 0: none
uniform int u_lightCount;
uniform bool u_lighting;
uniform vec4 u_diffuse;
uniform vec3 u_ambient;
uniform vec3 u_specular;
uniform vec3 u_emissive;
uniform float u_shininess;

// GL's spot exponent times the soft edge, as runtime/gl/shaders.cpp's spot_falloff.
float spotFalloff(int i, float cosAngle) {
  vec4 f = u_lightFalloff[i];
  float factor = f.x > 0.0 ? pow(max(cosAngle, 0.0), f.x) : 1.0;
  if (f.z != 0.0) factor *= clamp((cosAngle - u_lightSpot[i].w) / (f.y - u_lightSpot[i].w), 0.0, 1.0);
  return factor;
}

vec4 shade(vec3 P, vec3 N) {
  if (!u_lighting) return vec4(clamp(u_diffuse.rgb + u_emissive, 0.0, 1.0), u_diffuse.a);
  vec3 color = u_emissive + u_ambient;
  for (int i = 0; i < ${MAX_LIGHTS}; ++i) {
    if (i >= u_lightCount) break;
    vec3 to_light = u_lightPosition[i].w == 0.0 ? u_lightPosition[i].xyz
                                                : u_lightPosition[i].xyz - P;
    vec3 L = normalize(to_light);
    float cosAngle = dot(-L, u_lightSpot[i].xyz);
    if (u_lightSpot[i].w > -1.0 && cosAngle < u_lightSpot[i].w) continue;
    float attenuation = 1.0;
    if (u_lightAttenuation[i].w != 0.0) {
      float d = length(to_light);
      attenuation = 1.0 / max(dot(u_lightAttenuation[i].xyz, vec3(1.0, d, d * d)), 1e-30);
    }
    if (u_lightFalloff[i].w != 0.0) attenuation *= spotFalloff(i, cosAngle);
    color += (attenuation * u_lightAmbient[i]) * u_ambient;
    float diffuse = max(dot(N, L), 0.0);
    color += ((attenuation * diffuse) * u_lightDiffuse[i]) * u_diffuse.rgb;
    if (diffuse > 0.0) {
      float nh = max(dot(N, normalize(L + vec3(0.0, 0.0, 1.0))), 0.0);
      float highlight = u_shininess > 0.0 ? pow(nh, u_shininess) : 1.0;
      color += ((attenuation * highlight) * u_lightSpecular[i]) * u_specular;
    }
  }
  return vec4(clamp(color, 0.0, 1.0), u_diffuse.a);
}
`;

export const vertexShader = /* glsl */ `
${common}
varying vec3 v_eyePosition;
varying vec3 v_eyeNormal;
varying vec2 v_uv;
varying vec4 v_color;
#ifdef EDGES
attribute vec3 triangle0;
attribute vec3 triangle1;
attribute vec3 triangle2;
// Whether the vertex's triangle faces the viewer (counter-clockwise on screen, as GL's default
// front face): the sign of the determinant of its clip-space x, y, w, which holds for
// triangles that cross the eye plane too.
bool frontFacing() {
  mat4 toClip = projectionMatrix * modelViewMatrix;
  vec4 a = toClip * vec4(triangle0, 1.0);
  vec4 b = toClip * vec4(triangle1, 1.0);
  vec4 c = toClip * vec4(triangle2, 1.0);
  return determinant(mat3(a.xyw, b.xyw, c.xyw)) > 0.0;
}
#endif
void main() {
  vec4 eye = modelViewMatrix * vec4(position, 1.0);
  vec3 normal_ = normalize(normalMatrix * normal);
  v_eyePosition = eye.xyz;
  v_eyeNormal = normal_;
  v_uv = uv;
#if defined(LIT) && defined(PER_VERTEX)
  v_color = shade(eye.xyz, normal_);
#else
  v_color = vec4(1.0);
#endif
  gl_Position = projectionMatrix * eye;
#ifdef EDGES
  if (!frontFacing()) gl_Position = vec4(0.0, 0.0, -2.0, 1.0);  // clipped: not drawn
#endif
}
`;

export const fragmentShader = /* glsl */ `
${common}
uniform vec3 u_color;       // unlit: what the wireframe draws
#ifdef TEXTURED
uniform sampler2D u_texture;
#endif
varying vec3 v_eyePosition;
varying vec3 v_eyeNormal;
varying vec2 v_uv;
varying vec4 v_color;
void main() {
#ifndef LIT
  gl_FragColor = vec4(u_color, 1.0);
#else
#ifdef PER_VERTEX
  vec4 color = v_color;
#else
  vec4 color = shade(v_eyePosition, normalize(v_eyeNormal));
#endif
#ifdef TEXTURED
  color *= texture2D(u_texture, v_uv);  // GL_MODULATE
#endif
  gl_FragColor = color;
#endif
}
`;
