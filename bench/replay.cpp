#include "replay.h"

#include <cstdio>
#include <fstream>
#include <iostream>

#include "cli_conventions.h"

namespace ajar::bench {

using Json = nlohmann::json;

std::string ReplayHtml(const Json& data, const std::string& viewer_js) {
  if (viewer_js.find("</script") != std::string::npos)
    throw ReplayError("the viewer bundle contains '</script', which would end its script element");
  // Inside <script type="application/json"> the only thing to keep out is "</script": JSON never
  // needs a raw '<' (strings may carry one), so every '<' is written as \u003c.
  const std::string json_text = data.dump();
  std::string escaped;
  escaped.reserve(json_text.size());
  for (char c : json_text) {
    if (c == '<') escaped += "\\u003c";
    else escaped += c;
  }
  std::string title = data.at("meta").at("mechanism").get<std::string>();
  std::string title_html;
  for (char c : title) {
    switch (c) {
      case '<': title_html += "&lt;"; break;
      case '>': title_html += "&gt;"; break;
      case '&': title_html += "&amp;"; break;
      default: title_html += c;
    }
  }
  std::string html;
  html.reserve(escaped.size() + viewer_js.size() + 1024);
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>ajar replay: " + title_html + "</title>\n";
  html += "<style>html,body{margin:0;height:100%;overflow:hidden;background:#f4f4f2;"
          "font:13px/1.4 system-ui,sans-serif}</style>\n</head>\n<body>\n";
  html += "<script type=\"application/json\" id=\"ajar-replay-data\">";
  html += escaped;
  html += "</script>\n<script>\n";
  html += viewer_js;
  html += "\n</script>\n</body>\n</html>\n";
  return html;
}

std::string ReplayViewerPath() { return AJAR_REPLAY_VIEWER_JS; }

ReplayCommand::ReplayCommand(CLI::App* app) {
  replay_ = app->add_subcommand(
      "replay",
      "A 3D replay of one episode from `ajar run --trace FILE.csv`, as one self-contained HTML "
      "file to open in a browser (bench/replay.h)");
  replay_->add_option("trace", trace_path_, "The trace (CSV) written by `ajar run --trace`")
      ->required()
      ->check(CLI::ExistingFile);
  replay_->add_option("--out", out_path_, "The HTML file to write")->required();
  replay_->add_option("--rate", rate_hz_, "Display frames per simulated second, (0, 1000]")
      ->capture_default_str();
}

int ReplayCommand::Run() const {
  if (!(rate_hz_ > 0 && rate_hz_ <= 1000)) {
    std::cerr << "ajar replay: --rate: expected a rate in (0, 1000] Hz, got " << rate_hz_ << "\n";
    return kExitUsage;
  }
  const std::string viewer_path = ReplayViewerPath();
  std::ifstream viewer_in(viewer_path, std::ios::binary);
  if (!viewer_in) {
    std::cerr << "ajar replay: the viewer bundle " << viewer_path
              << " is missing: build it with `cmake --build build --target ajar_replay_viewer` "
                 "(it needs node and npm: scripts/install-deps.sh, then configure again)\n";
    return kExitInputError;
  }
  const std::string viewer_js((std::istreambuf_iterator<char>(viewer_in)),
                              std::istreambuf_iterator<char>());
  std::ifstream in(trace_path_);
  if (!in) {
    std::cerr << "ajar replay: " << trace_path_ << ": cannot be read\n";
    return kExitInputError;
  }
  std::string html;
  try {
    const Trace trace = ReadTrace(in, trace_path_);
    const ReplayWorld world = LoadReplayWorld(trace);
    ReplayOptions options;
    options.rate_hz = rate_hz_;
    html = ReplayHtml(BuildReplayData(trace, world, options), viewer_js);
    if (trace.dropped_torn_last_row)
      std::cerr
          << "ajar replay: " << trace_path_
          << ": its last line is cut short (a run killed while writing it?): replayed without it\n";
  } catch (const ReplayError& e) {
    const std::string what = e.what();
    // ReadTrace names the file itself; the checks after it do not.
    std::cerr << "ajar replay: " << (what.rfind(trace_path_, 0) == 0 ? "" : trace_path_ + ": ")
              << what << "\n";
    return kExitInputError;
  }
  std::ofstream out(out_path_, std::ios::binary);
  out << html;
  out.close();
  if (!out) {
    std::cerr << "ajar replay: --out: cannot write '" << out_path_ << "'\n";
    return kExitInputError;
  }
  std::printf("wrote %s (%.1f MB)\n", out_path_.c_str(), static_cast<double>(html.size()) / 1e6);
  return 0;
}

}  // namespace ajar::bench
