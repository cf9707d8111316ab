// Reads each DIR/<Type>.cdr (a RoadCast sample as its writer serializes it) with ROS 2's decoders
// from npm (@foxglove/rosmsg parses the package's .msg files, @foxglove/rosmsg2-serialization reads
// and writes CDR by them), prints one JSON line per sample, and exits 1 unless every sample decodes
// to its end and writes back to the very same bytes: then the .msg files describe the wire exactly.
// A type's definition is looked for in each package's msg folder given.
// Usage: node ros2_decode.js DIR PACKAGE/msg...
"use strict";
const fs = require("fs");
const path = require("path");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader, MessageWriter } = require("@foxglove/rosmsg2-serialization");

const [sampleDir, ...msgDirs] = process.argv.slice(2);
if (!sampleDir || msgDirs.length === 0) {
  console.error("usage: node ros2_decode.js DIR PACKAGE/msg...");
  process.exit(2);
}
// Every .msg given: { package, type, file }.
const messages = msgDirs.flatMap((dir) =>
  fs.readdirSync(dir).filter((f) => f.endsWith(".msg")).sort().map((f) => ({ package: path.basename(path.dirname(path.resolve(dir))), type: path.basename(f, ".msg"), file: path.join(dir, f) })));

// The type's definition followed by every other message given, each after its MSG: line as
// rosbag2 writes it (package/Type).
function definition(type) {
  const top = messages.find((m) => m.type === type);
  if (!top) throw new Error(`no .msg for ${type}`);
  let text = fs.readFileSync(top.file, "utf8");
  for (const m of messages) {
    if (m === top) continue;
    text += `\n${"=".repeat(80)}\nMSG: ${m.package}/${m.type}\n${fs.readFileSync(m.file, "utf8")}`;
  }
  return text;
}

const plain = (_key, value) => (typeof value === "bigint" ? value.toString() : ArrayBuffer.isView(value) ? Array.from(value) : value);
let failed = 0;
const files = fs.readdirSync(sampleDir).filter((f) => f.endsWith(".cdr")).sort();
if (files.length === 0) {
  console.error(`no .cdr samples in ${sampleDir}`);
  process.exit(1);
}
for (const file of files) {
  const type = path.basename(file, ".cdr");
  const bytes = new Uint8Array(fs.readFileSync(path.join(sampleDir, file)));
  try {
    const definitions = parse(definition(type), { ros2: true });
    const message = new MessageReader(definitions).readMessage(bytes);
    const again = new MessageWriter(definitions).writeMessage(message);
    const same = again.length === bytes.length && again.every((b, i) => b === bytes[i]);
    if (!same) failed += 1;
    console.log(JSON.stringify({ type, bytes: bytes.length, written_back: again.length, same, message }, plain));
  } catch (e) {
    failed += 1;
    console.log(JSON.stringify({ type, bytes: bytes.length, error: String(e) }));
  }
}
process.exit(failed === 0 ? 0 : 1);
