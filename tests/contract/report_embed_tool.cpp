// report_embed_tool DATA.json OUT.html: embeds a report data file into the report page with
// ramo::sim::writeReport() (used by test_report_page on the sample data).
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "ramo/sim/report.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: report_embed_tool DATA.json OUT.html\n";
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  if (!in) {
    std::cerr << "report_embed_tool: cannot read " << argv[1] << "\n";
    return 2;
  }
  std::ostringstream data;
  data << in.rdbuf();
  try {
    ramo::sim::writeReport(argv[2], data.str());
  } catch (const std::runtime_error& e) {
    std::cerr << "report_embed_tool: " << e.what() << "\n";
    return 1;
  }
  std::cout << "report: " << argv[2] << (ramo::sim::reportTemplateAvailable() ? "" : " (fallback page)") << "\n";
  return 0;
}
