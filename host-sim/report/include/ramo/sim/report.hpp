#pragma once
/// The HTML report of `ramo sim` (issue 10): one self-contained page (three.js 3D replay,
/// uPlot fig. 7 plots, all inlined; opens offline from file://) with the report data JSON
/// embedded. The data format is the contract in docs/report.md ("report data").
#include <string>

namespace ramo::sim {

/// Writes a self-contained HTML report: the template with data_json embedded. The JSON is
/// embedded verbatim except that "</" becomes "<\/" and "<!--" becomes "\u003c!--" (both
/// only occur inside JSON strings, where they parse back to the same text), so no string in
/// the data can close the <script> element it sits in. data_json is not validated.
/// Throws std::runtime_error on I/O failure (path and reason in the message).
void writeReport(const std::string& html_path, const std::string& data_json);

/// The HTML that writeReport() writes, as a string.
[[nodiscard]] std::string renderReport(const std::string& data_json);

/// True when the full page template (3D replay and plots) was built, i.e. node and npm were
/// found at configure time. False: writeReport() writes a minimal page that says the
/// template was not built and points to report_data.json (the data is still embedded).
[[nodiscard]] bool reportTemplateAvailable();

}  // namespace ramo::sim
