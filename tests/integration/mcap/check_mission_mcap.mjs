// Reads a recorder's mission.mcap as a viewer would and checks it against the flight's log.csv and
// events.csv (tests/integration/test_mcap_recording.py runs it).
//   node check_mission_mcap.mjs indexed RESULTS_DIR [--may-lack=TOPIC,...]   the indexed reader of
//        @mcap/core (footer, summary, chunk and message indexes, CRCs), every message decoded with
//        @foxglove/omgidl-serialization from the file's own omgidl schemas; every topic there but
//        those it may lack (a flight without events)
//   node check_mission_mcap.mjs recover RESULTS_DIR   a file without its summary (a killed recorder):
//        the stream reader of @mcap/core, every whole chunk recovered and decoded
// Prints one JSON line of figures; exits 1, saying each failure on stderr, when a check fails.
import { open, readFile } from "node:fs/promises";
import path from "node:path";

import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";

const TOPICS = {
  "auv/state": "auv::msg::VehicleState",
  "auv/target": "auv::msg::TargetContact",
  "auv/heading_ref": "auv::msg::HeadingReference",
  "auv/rudder": "auv::msg::RudderCommand",
  "auv/event": "auv::msg::MissionEvent",
  "auv/counters": "auv::msg::ProcessCounters",
};
const APPLIED_NONE = 2n ** 64n - 1n;

const failures = [];
function check(ok, what) {
  if (!ok) failures.push(what);
  return ok;
}

// CRC-32 (zlib's), to check the DataEnd record independently of the reader.
const CRC_TABLE = Array.from({ length: 256 }, (_, i) => {
  let c = i;
  for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});
function crc32(bytes) {
  let c = 0xffffffff;
  for (const b of bytes) c = CRC_TABLE[(c ^ b) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

// A CSV file of the recorder (fields quoted with "" inside when they need it): a list of objects.
function parseCsv(text) {
  const rows = [];
  let row = [], field = "", quoted = false;
  for (let i = 0; i < text.length; i++) {
    const ch = text[i];
    if (quoted) {
      if (ch === '"' && text[i + 1] === '"') { field += '"'; i++; }
      else if (ch === '"') quoted = false;
      else field += ch;
    } else if (ch === '"') quoted = true;
    else if (ch === ",") { row.push(field); field = ""; }
    else if (ch === "\n") { row.push(field); rows.push(row); row = []; field = ""; }
    else field += ch;
  }
  const [header, ...body] = rows;
  return body.map((r) => Object.fromEntries(header.map((h, i) => [h, r[i]])));
}

// log.csv column -> [topic, field, kind]; kind: num (a %.17g double, nan as NaN), int, big, bool.
const COLUMNS = {
  seq: ["auv/state", "seq", "big"], stamp_s: ["auv/state", "stamp", "num"], x_m: ["auv/state", "x", "num"],
  y_m: ["auv/state", "y", "num"], psi_rad: ["auv/state", "psi", "num"], u_mps: ["auv/state", "u", "num"],
  v_mps: ["auv/state", "v", "num"], r_radps: ["auv/state", "r", "num"], p_radps: ["auv/state", "p", "num"],
  phi_rad: ["auv/state", "phi", "num"], rudder_rad: ["auv/state", "rudder", "num"],
  status: ["auv/state", "status", "int"], applied_seq: ["auv/state", "applied_seq", "applied"],
  target_x_m: ["auv/target", "x", "num"], target_y_m: ["auv/target", "y", "num"],
  target_valid: ["auv/target", "valid", "bool"], target_range_m: ["auv/target", "range", "num"],
  target_bearing_rad: ["auv/target", "bearing", "num"],
  psi_ref_rad: ["auv/heading_ref", "psi_ref", "num"], mode: ["auv/heading_ref", "mode", "int"],
  los_angle_rad: ["auv/heading_ref", "los_angle", "num"],
  waypoint_index: ["auv/heading_ref", "waypoint_index", "int"],
  waypoints_reached: ["auv/heading_ref", "waypoints_reached", "int"],
  cross_track_error_m: ["auv/heading_ref", "cross_track_error", "num"],
  mission_complete: ["auv/heading_ref", "mission_complete", "bool"],
  delta_cmd_rad: ["auv/rudder", "delta", "num"], solver: ["auv/rudder", "solver", "int"],
  cost: ["auv/rudder", "cost", "num"], optimal_cost: ["auv/rudder", "optimal_cost", "num"],
  failsafe: ["auv/rudder", "failsafe", "bool"],
};
const MISSING_BIT = { "auv/target": 1, "auv/heading_ref": 2, "auv/rudder": 4 };

function same(kind, csv, value) {
  switch (kind) {
    case "num": {
      const expected = /nan/i.test(csv) ? NaN : Number(csv);
      return Object.is(expected, value) || (expected === 0 && value === 0) || (Number.isNaN(expected) && Number.isNaN(value));
    }
    case "int": return Number(csv) === value;
    case "big": return BigInt(csv) === value;
    case "bool": return (csv === "1") === value;
    case "applied": return (csv === "-1" ? APPLIED_NONE : BigInt(csv)) === value;
  }
  return false;
}

// Every row of log.csv against the decoded samples of its tick (the last one of each seq per topic),
// field by field; the samples a row marks missing are not compared.
function compareWithLog(decoded, rows) {
  const bySeq = {};
  for (const topic of Object.keys(MISSING_BIT).concat("auv/state")) {
    bySeq[topic] = new Map();
    for (const m of decoded[topic] ?? []) bySeq[topic].set(m.seq, m);
  }
  let compared = 0;
  for (const row of rows) {
    const seq = BigInt(row.seq);
    let whole = true;
    for (const [column, [topic, field, kind]] of Object.entries(COLUMNS)) {
      if (MISSING_BIT[topic] && Number(row.missing) & MISSING_BIT[topic]) continue;
      const m = bySeq[topic].get(seq);
      if (!check(m !== undefined, `tick ${seq}: no ${topic} sample in mission.mcap`)) { whole = false; break; }
      whole = check(same(kind, row[column], m[field]), `tick ${seq} ${column}: log.csv ${row[column]}, mission.mcap ${m[field]}`) && whole;
    }
    if (whole) compared++;
  }
  return compared;
}

function decoderFor(schemas, decoders, channel) {
  if (!decoders.has(channel.id)) {
    const schema = schemas.get(channel.schemaId);
    check(schema !== undefined, `channel ${channel.topic}: no schema ${channel.schemaId}`);
    check(schema.encoding === "omgidl", `schema ${schema.name}: encoding ${schema.encoding}, not omgidl`);
    check(channel.messageEncoding === "cdr", `channel ${channel.topic}: message encoding ${channel.messageEncoding}`);
    check(TOPICS[channel.topic] === schema.name, `channel ${channel.topic}: schema ${schema.name}`);
    decoders.set(channel.id, new MessageReader(schema.name, parseIDL(new TextDecoder().decode(schema.data))));
  }
  return decoders.get(channel.id);
}

// Decodes one message into decoded[topic]; checks its framing and times.
function decodeInto(decoded, decoder, channel, message) {
  const d = message.data;
  check(d.length >= 4 && d[0] === 0 && d[1] === 1 && d[2] === 0 && d[3] === 0,
        `${channel.topic}: not XCDR1 little-endian (encapsulation ${Array.from(d.slice(0, 4))})`);
  check(message.publishTime > 0n && message.publishTime <= message.logTime &&
        message.logTime - message.publishTime < 10_000_000_000n,
        `${channel.topic}: publish time ${message.publishTime} and log time ${message.logTime} are not a sample's`);
  try {
    (decoded[channel.topic] ??= []).push(decoder.readMessage(d));
  } catch (e) {
    check(false, `${channel.topic}: cannot decode a message of ${d.length} bytes: ${e.message}`);
  }
}

async function indexed(file) {
  const handle = await open(file, "r");
  const size = (await handle.stat()).size;
  const readable = {
    size: async () => BigInt(size),
    read: async (offset, length) => {
      const buf = new Uint8Array(Number(length));
      await handle.read(buf, 0, buf.length, Number(offset));
      return buf;
    },
  };
  const reader = await McapIndexedReader.Initialize({ readable });
  const figures = { chunks: reader.chunkIndexes.length, messages: 0, seek_window_messages: 0 };
  check(reader.statistics !== undefined, "no Statistics record in the summary");
  check(reader.chunkIndexes.length > 0, "no ChunkIndex record in the summary");
  check(reader.header.library.startsWith("auv_recorder "), `header library ${reader.header.library}`);
  // The DataEnd CRC, computed here over every byte before the DataEnd record.
  const whole = await readFile(file);
  check(reader.dataSectionCrc === crc32(whole.subarray(0, Number(reader.dataEndOffset))),
        `DataEnd CRC ${reader.dataSectionCrc} is not that of the data section`);
  const decoded = {}, decoders = new Map();
  const all = [];
  for await (const message of reader.readMessages({ validateCrcs: true })) {
    const channel = reader.channelsById.get(message.channelId);
    decodeInto(decoded, decoderFor(reader.schemasById, decoders, channel), channel, message);
    all.push(message);
    figures.messages++;
  }
  check(BigInt(figures.messages) === reader.statistics.messageCount,
        `${figures.messages} messages read, Statistics says ${reader.statistics.messageCount}`);
  for (const [id, count] of reader.statistics.channelMessageCounts)
    check(BigInt((decoded[reader.channelsById.get(id).topic] ?? []).length) === count,
          `${reader.channelsById.get(id).topic}: Statistics counts ${count}`);
  // A seek: the messages of the middle third of the flight, of one topic, through the indexes,
  // are exactly those of the full read.
  const start = reader.statistics.messageStartTime, end = reader.statistics.messageEndTime;
  const from = start + (end - start) / 3n, to = start + (2n * (end - start)) / 3n;
  const stateId = [...reader.channelsById.values()].find((c) => c.topic === "auv/state")?.id;
  const expected = all.filter((m) => m.channelId === stateId && m.logTime >= from && m.logTime <= to);
  const seen = [];
  for await (const m of reader.readMessages({ topics: ["auv/state"], startTime: from, endTime: to })) seen.push(m);
  figures.seek_window_messages = seen.length;
  check(seen.length === expected.length && seen.every((m, i) => m.logTime === expected[i].logTime && m.sequence === expected[i].sequence),
        `a seek to [${from}, ${to}] on auv/state gave ${seen.length} messages, the full read ${expected.length}`);
  await handle.close();
  return { decoded, figures };
}

async function recover(file) {
  const bytes = await readFile(file);
  const reader = new McapStreamReader({ validateCrcs: true });
  reader.append(bytes);
  const schemas = new Map(), channels = new Map(), decoders = new Map(), decoded = {};
  const figures = { messages: 0, footer: false, data_end: false };
  for (;;) {
    let record;
    try {
      record = reader.nextRecord();
    } catch (e) {
      check(false, `the stream reader failed: ${e.message}`);
      break;
    }
    if (record === undefined) break;
    if (record.type === "Schema") schemas.set(record.id, record);
    if (record.type === "Channel") channels.set(record.id, record);
    if (record.type === "Footer") figures.footer = true;
    if (record.type === "DataEnd") figures.data_end = true;
    if (record.type === "Message") {
      const channel = channels.get(record.channelId);
      decodeInto(decoded, decoderFor(schemas, decoders, channel), channel, record);
      figures.messages++;
    }
  }
  figures.bytes_left = reader.bytesRemaining();
  return { decoded, figures };
}

const [mode, dir, option] = process.argv.slice(2);
const mayLack = option?.startsWith("--may-lack=") ? option.slice("--may-lack=".length).split(",") : [];
if (!["indexed", "recover"].includes(mode) || !dir) {
  console.error("usage: node check_mission_mcap.mjs indexed|recover RESULTS_DIR");
  process.exit(2);
}
const file = path.join(dir, "mission.mcap");
const { decoded, figures } = mode === "indexed" ? await indexed(file) : await recover(file);
figures.topics = Object.fromEntries(Object.entries(decoded).map(([t, ms]) => [t, ms.length]));
const rows = parseCsv(await readFile(path.join(dir, "log.csv"), "utf8"));
if (mode === "indexed") {
  for (const topic of Object.keys(TOPICS))
    check(mayLack.includes(topic) || (decoded[topic] ?? []).length > 0, `no ${topic} message`);
  figures.ticks_compared = compareWithLog(decoded, rows);
  const states = decoded["auv/state"] ?? [];
  const lastRow = rows[rows.length - 1];
  figures.last_state_is_last_row = lastRow !== undefined && states.length > 0 &&
      Object.entries(COLUMNS).every(([c, [t, f, k]]) => t !== "auv/state" || same(k, lastRow[c], states[states.length - 1][f]));
  check(figures.last_state_is_last_row, "the last state of mission.mcap is not log.csv's last row");
  // events.csv: the same events, in the same order.
  const events = parseCsv(await readFile(path.join(dir, "events.csv"), "utf8"));
  const recorded = decoded["auv/event"] ?? [];
  check(events.length === recorded.length, `events.csv has ${events.length} events, mission.mcap ${recorded.length}`);
  events.forEach((e, i) => {
    const r = recorded[i];
    check(r && BigInt(e.seq) === r.seq && e.source === r.source && e.code === r.code,
          `event ${i}: events.csv ${e.seq} ${e.source} ${e.code}, mission.mcap ${r?.seq} ${r?.source} ${r?.code}`);
  });
  figures.events_compared = events.length;
} else {
  // Recovered ticks: those whose four samples all made it to disk before the kill.
  const states = new Set((decoded["auv/state"] ?? []).map((m) => m.seq));
  const recovered = rows.filter((r) => states.has(BigInt(r.seq)) && ["auv/target", "auv/heading_ref", "auv/rudder"]
      .every((t) => (decoded[t] ?? []).some((m) => m.seq === BigInt(r.seq))));
  figures.ticks_compared = compareWithLog(decoded, recovered);
}
console.log(JSON.stringify(figures));
for (const f of failures.slice(0, 20)) console.error(`mission.mcap: ${f}`);
if (failures.length > 20) console.error(`mission.mcap: ... and ${failures.length - 20} more`);
process.exit(failures.length ? 1 : 0);
