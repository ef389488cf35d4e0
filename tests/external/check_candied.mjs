// Decodes frames decoded by hilbench's codec with the npm package candied and compares the
// physical values.
//   node check_candied.mjs robot.dbc frames.jsonl    frames from `hil_dbc synth`
//   node check_candied.mjs --corpus DIR HIL_DBC      every DIR/*.dbc candied can read, with random
//                                                    frames from `hil_dbc sample` (Intel integer
//                                                    signals only: candied is wrong for Motorola)
// candied is correct for Intel signals (all of robot.dbc); it clamps values to [min, max].
import { readFileSync, readdirSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { Dbc, Can } from 'candied';

if (process.argv[2] === '--corpus') process.exit(checkCorpus(process.argv[3], process.argv[4]));

// Our values for the signals candied can be held to: [value, intel, integer, min, max] each.
function comparable(signals) {
  const out = {};
  for (const [name, [v, intel, integer, min, max]] of Object.entries(signals))
    if (intel && integer) out[name] = min < max ? Math.min(Math.max(v, min), max) : v;  // candied clamps
  return out;
}

// CANdb++ long names: hilbench names a signal by its SystemSignalLongSymbol, candied by the SG_ name.
function shortNames(text) {
  const out = new Map();
  for (const m of text.matchAll(/BA_\s+"SystemSignalLongSymbol"\s+SG_\s+\d+\s+(\w+)\s+"([^"]*)"/g)) out.set(m[2], m[1]);
  return out;
}

// Ids whose reading hilbench tolerated (no extended flag above 11 bits, bits 29-30 set): candied
// takes them another way, so it cannot be asked about those frames.
function ambiguousIds(path, hilDbc) {
  let out = '';
  try { out = execFileSync(hilDbc, ['check', path], { encoding: 'utf8' }); } catch { return false; }
  return /\[id-(beyond-11-bits|high-bits)\]/.test(out);
}

function checkCorpus(dir, hilDbc) {
  let files = 0, unreadable = 0, compared = 0, failures = 0, skipped = 0;
  for (const name of readdirSync(dir).filter((n) => n.endsWith('.dbc')).sort()) {
    const path = `${dir}/${name}`;
    const can = new Can();
    try {
      // The corpus states its expectations in // lines, which are not DBC: candied gets them blank.
      can.database = new Dbc().load(readFileSync(path, 'utf8').replace(/^\/\/.*$/gm, ''));
    } catch (e) {
      console.log(`${name}: candied cannot read it (${String(e.message ?? e).slice(0, 80)})`);
      unreadable++;
      continue;
    }
    files++;
    const short = shortNames(readFileSync(path, 'utf8'));
    const ambiguous = ambiguousIds(path, hilDbc);
    const lines = execFileSync(hilDbc, ['sample', path, '--count', '50', '--seed', '3'], { encoding: 'utf8' });
    for (const line of lines.split('\n').filter(Boolean)) {
      const f = JSON.parse(line);
      const bytes = f.data.match(/../g)?.map((h) => parseInt(h, 16)) ?? [];
      const bound = can.decode(can.createFrame(f.extended ? (f.id | 0x80000000) >>> 0 : f.id, bytes, f.extended));
      if (!bound && ambiguous) {
        skipped++;
        continue;
      }
      for (const [sig, ours] of Object.entries(comparable(f.signals))) {
        const theirs = bound?.boundSignals.get(short.get(sig) ?? sig)?.value;
        compared++;
        if (theirs === undefined || Math.abs(theirs - ours) > 1e-9 * Math.max(1, Math.abs(ours))) {
          console.error(`${name} ${f.message}.${sig} data ${f.data}: hilbench ${ours}, candied ${theirs}`);
          failures++;
        }
      }
    }
  }
  console.log(`candied: ${files} corpus files read (${unreadable} not), ${compared} signal values compared, ` +
              `${failures} mismatches; ${skipped} frames skipped (ids candied reads another way)`);
  return failures === 0 && compared > 0 ? 0 : 1;
}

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
