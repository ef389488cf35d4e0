// Decodes frames encoded by hilbench's codec with the npm package candied and compares the
// physical values. Usage: node check_candied.mjs robot.dbc frames.jsonl
// candied is correct for Intel signals (all of robot.dbc); it clamps values to [min, max].
import { readFileSync } from 'node:fs';
import { Dbc, Can } from 'candied';

const [dbcPath, jsonlPath] = process.argv.slice(2);
const dbc = new Dbc();
const can = new Can();
can.database = dbc.load(readFileSync(dbcPath, 'utf8'));

let frames = 0, signals = 0, failures = 0;
for (const line of readFileSync(jsonlPath, 'utf8').split('\n')) {
  if (!line) continue;
  const f = JSON.parse(line);
  if (!f.message) continue;  // a frame of a kind robot.dbc has none of
  const bytes = f.data.match(/../g)?.map((h) => parseInt(h, 16)) ?? [];
  const bound = can.decode(can.createFrame(f.extended ? (f.id | 0x80000000) >>> 0 : f.id, bytes, f.extended));
  frames++;
  if (!bound) {
    console.error(`frame ${frames}: candied does not know id ${f.id}`);
    failures++;
    continue;
  }
  for (const [name, ours] of Object.entries(f.signals)) {
    const theirs = bound.boundSignals.get(name)?.value;
    signals++;
    const tol = 1e-9 * Math.max(1, Math.abs(ours));
    if (theirs === undefined || Math.abs(theirs - ours) > tol) {
      console.error(`${f.message}.${name}: hilbench ${ours}, candied ${theirs}`);
      failures++;
    }
  }
}
console.log(`candied: ${frames} frames, ${signals} signals compared, ${failures} mismatches`);
process.exit(failures === 0 && frames > 0 ? 0 : 1);
