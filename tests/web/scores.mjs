// A screenshot held against `orrery render`'s frame with orrery_conformance --compare: the
// block score for lit scenes, the line F1 of the white geometry for wireframe ones.
import { tool } from './environment.mjs';

// Both looks pass at 0.9: the bar for the block score, and the same for the lines
// (matched within 2 px).
export const MIN_SCORE = 0.9;

// The scores of `ours` (a PNG path) against `reference` (a PNG path of the same size).
export function compareImages(ours, reference) {
  return JSON.parse(tool('orrery_conformance', ['--compare', ours, reference, '--json']));
}

// The one score that judges a frame of a scene of `kind` ('lit' or 'wireframe').
export function frameScore(scores, kind) {
  return kind === 'wireframe' ? scores.geometry.f1 : scores.block_score;
}

export function describeScores(scores) {
  return (
    `block_score ${scores.block_score} (error ${scores.block_error}, black ` +
    `${scores.block_black_error}), geometry_f1 ${scores.geometry.f1}, ` +
    `silhouette_f1 ${scores.silhouette.f1}`
  );
}
