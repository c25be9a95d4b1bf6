// Validates glTF files with the Khronos glTF validator and prints one JSON report per file.
// Usage: node gltf_validate.mjs VALIDATOR_MODULE FILE...
// Degenerate triangles are raised to errors so the geometry tests and the validator agree.
import { readFile } from "node:fs/promises";
import path from "node:path";
import { pathToFileURL } from "node:url";

const [modulePath, ...files] = process.argv.slice(2);
const validator = await import(pathToFileURL(path.resolve(modulePath)).href);

const reports = [];
for (const file of files) {
  const data = new Uint8Array(await readFile(file));
  const report = await validator.validateBytes(data, {
    uri: path.basename(file),
    maxIssues: 100,
    severityOverrides: { ACCESSOR_INDEX_TRIANGLE_DEGENERATE: 0 },
    externalResourceFunction: (uri) =>
      readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))).then(
        (bytes) => new Uint8Array(bytes),
      ),
  });
  reports.push({
    file,
    errors: report.issues.numErrors,
    warnings: report.issues.numWarnings,
    infos: report.issues.numInfos,
    messages: report.issues.messages.map((m) => `${m.severity} ${m.code} ${m.pointer ?? ""}: ${m.message}`),
    info: report.info ?? null,
  });
}
process.stdout.write(JSON.stringify(reports, null, 2) + "\n");
