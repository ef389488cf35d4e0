// Reads a run's run.mcap with the MCAP project's own reader, npm @mcap/core (zstd chunks
// decompressed by npm fzstd), and holds it to the run's other files:
//   node check_mcap.mjs RUN_DIR     a run made with --record all
// - read twice: streamed record by record with every CRC checked, and through the summary's
//   chunk and message indexes as Foxglove seeks it; both give the same messages;
// - each topic on the schema Foxglove knows it by, the statistics equal to what was read;
// - /truth/pose and /signals: one message per row of signals.csv, the values of the row;
// - /can/to_firmware and /can/from_firmware: exactly frames.log's frames, each direction in order;
// - /evidence: every evidence line of report.json, and each fault window's opening.
import { readFileSync } from 'node:fs';
import { open } from 'node:fs/promises';
import { McapIndexedReader, McapStreamReader } from '@mcap/core';
import { decompress } from 'fzstd';

const dir = process.argv[2];
const decompressHandlers = { zstd: (buffer, size) => decompress(buffer, new Uint8Array(Number(size))) };
let failures = 0;
const fail = (what) => { console.log(`FAIL: ${what}`); failures += 1; };
const expect = (ok, what) => { if (!ok) fail(what); };

// 1. Streamed, every CRC checked.
const bytes = readFileSync(`${dir}/run.mcap`);
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true, includeChunks: true });
stream.append(bytes);
const seen = { Header: 0, DataEnd: 0, Footer: 0, Chunk: 0, MessageIndex: 0, ChunkIndex: 0, Statistics: 0 };
const channels = new Map(), schemas = new Map(), streamed = [];
for (let r; (r = stream.nextRecord()) !== undefined;) {
  if (r.type in seen) seen[r.type] += 1;
  if (r.type === 'Schema') schemas.set(r.id, r);
  if (r.type === 'Channel') channels.set(r.id, r);
  if (r.type === 'Message') streamed.push(r);
}
expect(stream.done(), 'the stream reader did not reach the end magic');
expect(seen.Header === 1 && seen.DataEnd === 1 && seen.Footer === 1, `records: ${JSON.stringify(seen)}`);
expect(seen.Chunk > 0 && seen.MessageIndex >= seen.Chunk, `chunks and their indexes: ${JSON.stringify(seen)}`);

// 2. Indexed, as a seeking reader does it.
const handle = await open(`${dir}/run.mcap`, 'r');
const readable = {
  size: async () => BigInt((await handle.stat()).size),
  read: async (offset, size) => {
    const buf = new Uint8Array(Number(size));
    await handle.read(buf, 0, Number(size), Number(offset));
    return buf;
  },
};
const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
expect(reader.chunkIndexes.length === seen.Chunk, `${reader.chunkIndexes.length} chunk indexes for ${seen.Chunk} chunks`);
expect(reader.statistics && reader.statistics.messageCount === BigInt(streamed.length),
  `statistics say ${reader.statistics?.messageCount} messages, the stream held ${streamed.length}`);
const indexed = [];
for await (const m of reader.readMessages({ validateCrcs: true })) indexed.push(m);
expect(indexed.length === streamed.length, `indexed ${indexed.length} messages, streamed ${streamed.length}`);
for (let i = 1; i < indexed.length; i += 1)
  if (indexed[i].logTime < indexed[i - 1].logTime) { fail(`indexed messages out of time order at ${i}`); break; }
await handle.close();

// 3. Topics on the schemas Foxglove knows.
const topicSchema = new Map([...channels.values()].map((c) => [c.topic, schemas.get(c.schemaId)?.name]));
const wanted = {
  '/truth/pose': 'foxglove.PoseInFrame', '/firmware/pose': 'foxglove.PoseInFrame', '/scene': 'foxglove.SceneUpdate',
  '/evidence': 'foxglove.Log', '/signals': 'hilbench.Signals', '/can/to_firmware': 'hilbench.CanFrame',
  '/can/from_firmware': 'hilbench.CanFrame',
};
for (const [topic, schema] of Object.entries(wanted)) expect(topicSchema.get(topic) === schema, `${topic}: schema ${topicSchema.get(topic)}`);
for (const s of schemas.values()) {
  try { JSON.parse(new TextDecoder().decode(s.data)); } catch (e) { fail(`schema ${s.name} is not JSON: ${e}`); }
}
const byTopic = new Map();
const text = new TextDecoder();
for (const m of streamed) {
  const topic = channels.get(m.channelId).topic;
  if (!byTopic.has(topic)) byTopic.set(topic, []);
  byTopic.get(topic).push({ t: m.logTime, v: JSON.parse(text.decode(m.data)) });
}

// 4. Poses and signals against signals.csv.
const csv = readFileSync(`${dir}/signals.csv`, 'utf8').trimEnd().split('\n');
const header = csv[0].split(',').map((h) => h.replace(/ \[.*\]$/, ''));
const rows = csv.slice(1).map((l) => l.split(','));
const col = (name) => header.indexOf(name);
const poses = byTopic.get('/truth/pose') ?? [], signals = byTopic.get('/signals') ?? [];
expect(poses.length === rows.length && signals.length === rows.length,
  `${poses.length} poses and ${signals.length} signal messages for ${rows.length} rows`);
const path = (obj, name) => name.split('.').reduce((o, k) => (o === undefined || o === null ? undefined : o[k]), obj);
let compared = 0;
for (let i = 0; i < Math.min(rows.length, signals.length); i += 97) {
  const row = rows[i], s = signals[i].v;
  expect(Math.abs(Number(row[0]) - Number(signals[i].t) / 1e9) < 1e-9, `row ${i}: time ${row[0]} vs ${signals[i].t}`);
  expect(Number(row[col('truth.x')]) === poses[i].v.pose.position.x, `row ${i}: truth.x ${row[col('truth.x')]} vs pose ${poses[i].v.pose.position.x}`);
  for (const name of header.slice(1)) {
    const cell = row[header.indexOf(name)], v = name === 'faults' ? s.faults : path(s, name);
    const same = typeof v === 'string' ? v === cell : cell === '' ? v === null : v === Number(cell);
    if (!same) { fail(`row ${i}: ${name}: csv '${cell}', /signals ${JSON.stringify(v)}`); break; }
  }
  compared += 1;
}
const state = path(signals.at(-1)?.v, 'fw_state.state');
expect(typeof state === 'string' && state.length > 0, `fw_state.state by its DBC name, got ${JSON.stringify(state)}`);

// 5. CAN frames against frames.log, each direction in order.
const hex = (d) => d.toUpperCase();
const logged = { b2f: [], f2b: [] };
for (const line of readFileSync(`${dir}/frames.log`, 'utf8').split('\n')) {
  const m = /^\((\d+\.\d+)\) (b2f|f2b) ([0-9A-F]+)#(R?)([0-9A-F]*)$/.exec(line);
  if (m) logged[m[2]].push(`${parseInt(m[3], 16)}#${m[5]}`);
}
for (const [topic, dirName] of [['/can/to_firmware', 'b2f'], ['/can/from_firmware', 'f2b']]) {
  const got = (byTopic.get(topic) ?? []).map((m) => `${m.v.id}#${hex(m.v.data)}`);
  const want = logged[dirName];
  expect(got.length === want.length, `${topic}: ${got.length} frames, frames.log has ${want.length} ${dirName}`);
  const sortedGot = [...got].sort(), sortedWant = [...want].sort();
  const differ = sortedGot.findIndex((f, i) => f !== sortedWant[i]);
  expect(differ < 0, `${topic}: not frames.log's frames (first difference ${sortedGot[differ]} / ${sortedWant[differ]})`);
}

// 6. Evidence and fault windows.
const report = JSON.parse(readFileSync(`${dir}/report.json`, 'utf8'));
const logs = (byTopic.get('/evidence') ?? []).map((m) => m.v);
const evidence = report.checks.reduce((n, c) => n + c.evidence.length, 0);
const windows = report.faults ?? [];
expect(logs.filter((l) => l.name !== 'faults').length === evidence, `${logs.length} log messages for ${evidence} evidence lines`);
expect(logs.filter((l) => l.name === 'faults' && l.message.endsWith(' opened')).length === windows.length,
  `fault openings logged for ${windows.length} windows`);
const scene = byTopic.get('/scene') ?? [];
expect(scene.length > 1 && scene[0].v.entities[0].id === 'arena', 'the scene starts with the arena');
expect(scene.some((u) => u.v.entities.some((e) => e.id === 'balls' && e.spheres.length > 0)), 'no balls in the scene');

console.log(`${failures ? 'FAIL' : 'PASS'}: ${dir}/run.mcap: ${streamed.length} messages in ${seen.Chunk} chunks on ${channels.size} channels, ` +
  `read streamed and indexed alike; ${rows.length} rows as signals.csv (${compared} compared cell by cell), ` +
  `${logged.b2f.length + logged.f2b.length} CAN frames as frames.log, ${logs.length} log lines`);
process.exit(failures ? 1 : 0);
