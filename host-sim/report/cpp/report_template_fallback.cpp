// The report template used when node/npm were not found at configure time: no 3D replay, no
// plots, only a note, the headline figures and the embedded data (docs/report.md).
#include <cstddef>

namespace ramo::sim::detail {
extern const unsigned char kReportTemplate[];
extern const std::size_t kReportTemplateSize;
extern const bool kReportTemplateBuilt;

const unsigned char kReportTemplate[] = R"html(<!DOCTYPE html>
<html lang="en">
<head><meta charset="utf-8"><title>ramo sim report (template not built)</title>
<style>body{font:14px/1.4 system-ui,sans-serif;margin:18px}pre{background:#f4f4f4;padding:8px;overflow:auto}</style>
</head>
<body>
<h1 id="title">ramo sim report</h1>
<p><strong>The report template was not built</strong>: node and npm were not found when ramo was
configured, so this page has no 3D replay and no plots. The data is in
<code>report_data.json</code> next to this file (and embedded below). Install Debian's
<code>nodejs</code> and <code>npm</code>, re-run cmake and rebuild to get the full report.</p>
<pre id="summary"></pre>
<script id="ramo-report-data" type="application/json">@@RAMO_REPORT_DATA@@</script>
<script>
try {
  var d = JSON.parse(document.getElementById('ramo-report-data').textContent);
  document.getElementById('title').textContent = 'ramo sim report: ' + (d.scenario || '');
  document.getElementById('summary').textContent = JSON.stringify({expected: d.expected, metrics: d.metrics}, null, 2);
} catch (e) {
  document.getElementById('summary').textContent = 'no report data: ' + e;
}
</script>
</body>
</html>
)html";
const std::size_t kReportTemplateSize = sizeof(kReportTemplate) - 1;  // without the final NUL
const bool kReportTemplateBuilt = false;
}  // namespace ramo::sim::detail
