// Placeholder until the controls land: the viewer runs without interaction.
export function installControls(app) {
  return app;
}
