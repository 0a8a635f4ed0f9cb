// The render loop: the clock advances by dt x speed (backwards when reversed) unless paused,
// the animation is set to that time modulo its duration (the runtime loops the scene), the
// lights are put in eye space, and the frame is drawn. The page's readiness and frame count go
// on <html data-orrery-ready data-orrery-frames> for tests.
import { AnimationMixer } from 'three';
import { updateLights } from './lights.js';

export function startLoop(app, doc) {
  const mixer = new AnimationMixer(app.gltf.scene);
  for (const clip of app.gltf.animations) mixer.clipAction(clip).play();
  let frames = 0;
  let last = null;
  const frame = (now) => {
    const dt = last === null ? 0 : Math.min((now - last) / 1000, 0.25);
    last = now;
    const clock = app.clock;
    if (!clock.paused) clock.time += dt * clock.speed * (clock.reverse ? -1 : 1);
    for (const fn of app.frameCallbacks) fn(dt);
    if (clock.duration > 0) {
      const t = ((clock.time % clock.duration) + clock.duration) % clock.duration;
      mixer.setTime(t);
    }
    app.scene.updateMatrixWorld();
    const camera = app.camera;
    camera.updateMatrixWorld();
    updateLights(app.lightUniforms, app.lights, app.view.lights, camera);
    app.renderer.render(app.scene, camera);
    frames += 1;
    doc.documentElement.dataset.orreryFrames = String(frames);
    if (frames === 1) doc.documentElement.dataset.orreryReady = '1';
    requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
}
