// Writes a synthetic pipeline folder for mcsda report: DIR/stages/*.json in the shapes the
// pipeline's stages write (Docs/Report.md), small but complete, and DIR/run.json. The numbers
// come from a fixed linear congruential generator, so every run writes the same files.
// Usage: node reportStages.js DIR
'use strict';
const fs = require('fs');
const path = require('path');

const dir = process.argv[2];
if(!dir) {
  console.error('Usage: node reportStages.js DIR');
  process.exit(2);
}
let state = 12345;
const random = () => (state = (state * 1103515245 + 12345) % 2147483648) / 2147483648;
const mi = (mean, spread = 0.05) => ({ mean, low: mean - spread, high: mean + spread, clipped: false, count: 4 });
const side = (reward, traceLength = 0) => {
  const s = { reward, interceptions: Math.floor(10 * random()), teamInterceptions: Math.floor(20 * random()), goals: Math.floor(3 * random()), shots: Math.floor(5 * random()), possession: random() };
  if(traceLength)
    s.trace = Array.from({ length: traceLength }, () => reward + 0.1 * (random() - 0.5));
  return s;
};
const configuration = (policy, iteration, traceLength = 0) => ({
  policy, pairs: 2, matches: 4,
  reward: { learner: mi(0.8 + iteration / 5000), baseline: mi(0.75), difference: mi(0.05 + iteration / 5000, 0.03) },
  interceptions: { learner: mi(30 + iteration / 50, 3), baseline: mi(15, 2), difference: mi(15 + iteration / 50, 4), learnerSum: 120 + iteration / 10, baselineSum: 60,
    ratio: { value: 2 + iteration / 1000, low: 1.6 + iteration / 1000, high: 2.4 + iteration / 1000, method: 'bootstrap' } },
  teamInterceptions: { learner: mi(50, 4), baseline: mi(45, 4) },
  goals: { learnerSum: 5, baselineSum: 6 - iteration / 100, learner: mi(1.25, 0.5), baseline: mi(1.5 - iteration / 400, 0.5), difference: mi(iteration / 400 - 0.25, 0.8), wins: 1, draws: 2, losses: 1 },
  shots: { learner: mi(3, 1), baseline: mi(3.5, 1) },
  possession: { learner: mi(0.5, 0.05), baseline: mi(0.5, 0.05) },
  perMatch: [5001, 5001, 5002, 5002].map((seed, m) => ({ seed, learnerTeam: m % 2, learner: side(0.85, traceLength), baseline: side(0.8, traceLength) }))
});
const headToHead = (configurations) => ({ mode: 'headToHead', seeds: [5001, 5002], matchesPerPolicy: 4, scenarios: { learner: 'MCSDA', baseline: 'MCSDA' },
  baseline: 'Config/Policies/mcsdaImitation.cfg', intervals: 'Student t on the paired differences; bootstrap for the ratio', configurations, wallSeconds: 12.5 });
// A defender's heat maps (20 x 14 cells of 500 mm), a blob around a centre that depends on the policy.
const grid = (cx, cy) => Array.from({ length: 14 }, (_, r) => Array.from({ length: 20 }, (_, c) => Math.round(100 * Math.exp(-((c - cx) ** 2 + (r - cy) ** 2) / 8))));
const diagnosis = (p) => ({ cellSize: 500, columns: 20, rows: 14, onField: grid(4 + p, 7), fromBall: grid(9 - p / 2, 7),
  concededGoals: [{ ball: [-3000, 500], defender: [-3500, 0], keeper: [-4300, 0], atShot: true, defenderToSegment: 300, goalSide: true }] });
const evaluation = (files) => ({ matches: 4, seeds: [5001, 5002, 5003, 5004], scenarios: ['MCSDA', 'DirectAttack'], wallSeconds: 3.5,
  policies: files.map((file, p) => ({ file, baseline: p === 0, reward: mi(0.7 + 0.01 * p), defenderInterceptions: 7.5 + p, teamInterceptions: 20.25, goalsScored: p, goalsConceded: 4,
    difference: p === 0 ? null : mi(0.01 * p, 0.02), diagnosis: diagnosis(p) })) });
const train = (iterations, init) => ({ iterations, iterationsThisRun: iterations, seed: 1, samples: 1000, policy: 'out/policy.cfg', wallSeconds: 42, timings: {}, written: [], rollInLogs: 0, init,
  perIteration: Array.from({ length: iterations }, (_, i) => ({ iteration: i + 1, meanValue: 0.5 + 0.3 * (1 - Math.exp(-(i + 1) / (init === 'none' ? 150 : 50))) })) });
const iterations = [100, 200, 300, 400, 500];
const policies = iterations.map((i) => 'out/mcsdaIteration' + i + '.cfg');
const curve = (folder) => evaluation([folder + '/mcsdaImitation.cfg', ...[50, 100, 150, 200, 250, 300].map((i) => folder + '/mcsdaIteration' + i + '.cfg')]);
const stages = {
  collect: { demonstrations: 1000, matches: 100, seed: 1, scenarios: ['Default', 'DirectAttack'], dataset: 'out/data.dat', recognised: 990, correct: 950, accuracy: 0.95, misidentified: 10,
    misidentifiedAs: {}, periodsPlaying: 100, periodsInRange: 90, confusion: [], wallSeconds: 60 },
  train: train(500, 'imitation'),
  trainNone: train(300, 'none'),
  headToHead: headToHead(policies.map((p, k) => configuration(p, iterations[k]))),
  initialisation: headToHead([configuration('out/init/mcsdaIteration300.cfg', 300, 120)]),
  expert: evaluation(['Config/Policies/mcsdaImitation.cfg', ...policies]),
  otherOpponent: evaluation(['Config/Policies/mcsdaImitation.cfg', ...policies]),
  curveInitialised: curve('out/init'),
  curveNone: curve('out/none'),
  // The second preset (goalSide): its training, head-to-head and evaluations.
  trainGoalSide: train(500, 'imitation'),
  headToHeadGoalSide: headToHead(iterations.map((i, k) => configuration('goal/mcsdaIteration' + i + '.cfg', iterations[k]))),
  expertGoalSide: evaluation(['goal/mcsdaImitation.cfg', ...iterations.map((i) => 'goal/mcsdaIteration' + i + '.cfg')]),
  otherOpponentGoalSide: evaluation(['goal/mcsdaImitation.cfg', ...iterations.map((i) => 'goal/mcsdaIteration' + i + '.cfg')])
};
fs.mkdirSync(path.join(dir, 'stages'), { recursive: true });
for(const [name, json] of Object.entries(stages))
  fs.writeFileSync(path.join(dir, 'stages', name + '.json'), JSON.stringify(json, null, 2) + '\n');
fs.writeFileSync(path.join(dir, 'run.json'), JSON.stringify({ commit: 'synthetic', version: 'mcsda 0.1', date: '2026-01-01T00:00:00Z', machine: 'test', totalWallSeconds: 180,
  seeds: { heldOut: [5001, 5100], used: [{ from: 1, to: 100, use: 'collect' }], training: [1, 500] }, parameters: { iterations: 500, rollouts: 8 },
  stages: Object.keys(stages).map((name) => ({ name, command: 'mcsda ' + name + ' --json stages/' + name + '.json', wallSeconds: 10, reused: false })) }, null, 2) + '\n');
