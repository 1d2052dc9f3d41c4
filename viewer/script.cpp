// The script parser: words, numbers and the `set` check with the scene file's own setters.
#include "viewer/script.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "render/scene_file.h"

namespace frep::viewer {

namespace {

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

double number(const std::string& w) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(w, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != w.size() || !std::isfinite(v))
    throw std::invalid_argument("'" + w + "' is not a finite number");
  return v;
}

int count(const std::string& w, int lo) {
  double v = number(w);
  if (v != std::floor(v) || v < lo || v > 1e6)
    throw std::invalid_argument("'" + w + "' is not a whole number >= " + std::to_string(lo));
  return static_cast<int>(v);
}

}  // namespace

Script parseScript(const std::string& text, const std::string& fileName) {
  Script script;
  script.file = fileName;
  std::istringstream in(text);
  std::string raw;
  for (int lineNo = 1; std::getline(in, raw); ++lineNo) {
    std::string body = raw.substr(0, raw.find('#'));
    std::vector<std::string> w = words(body);
    if (w.empty()) continue;
    auto fail = [&](const std::string& msg) {
      throw ScriptError(fileName + ":" + std::to_string(lineNo) + ": " + msg);
    };
    auto args = [&](size_t n) {
      if (w.size() != n + 1)
        fail(w[0] + ": expected " + std::to_string(n) + " argument" + (n == 1 ? "" : "s") +
             ", got " + std::to_string(w.size() - 1));
    };
    ScriptCommand c;
    c.line = lineNo;
    const std::string& op = w[0];
    try {
      if (op == "orbit" || op == "pan") {
        args(2);
        c.op = op == "orbit" ? ScriptOp::Orbit : ScriptOp::Pan;
        c.a = number(w[1]), c.b = number(w[2]);
      } else if (op == "zoom") {
        args(1);
        c.op = ScriptOp::Zoom;
        c.a = number(w[1]);
        if (!(c.a > 0)) fail("zoom: the factor must be positive");
      } else if (op == "time") {
        args(1);
        c.op = ScriptOp::Time;
        c.a = number(w[1]);
      } else if (op == "wait") {
        args(1);
        c.op = ScriptOp::Wait;
        c.a = count(w[1], 0);
      } else if (op == "wait-reload") {
        args(1);
        c.op = ScriptOp::WaitReload;
        c.a = number(w[1]);
        if (!(c.a > 0)) fail("wait-reload: the timeout must be positive");
      } else if (op == "bench") {
        args(1);
        c.op = ScriptOp::Bench;
        c.a = count(w[1], 1);
      } else if (op == "screenshot" || op == "save-scene") {
        args(1);
        c.op = op == "screenshot" ? ScriptOp::Screenshot : ScriptOp::SaveScene;
        c.value = w[1];
      } else if (op == "compare") {
        args(1);
        c.op = ScriptOp::Compare;
        if (w[1] == "off")
          c.a = 0;
        else if (w[1] == "side")
          c.a = 1;
        else if (w[1] == "diff")
          c.a = 2;
        else
          fail("compare: expected off, side or diff, got '" + w[1] + "'");
      } else if (op == "quit") {
        args(0);
        c.op = ScriptOp::Quit;
      } else if (op == "set") {
        if (w.size() < 2) fail("set: expected KEY VALUE");
        c.op = ScriptOp::Set;
        c.key = w[1];
        size_t at = body.find(w[1], body.find("set") + 3) + w[1].size();
        size_t a = body.find_first_not_of(" \t\r", at);
        size_t b = body.find_last_not_of(" \t\r");
        c.value = a == std::string::npos ? "" : body.substr(a, b - a + 1);
        Scene probe;  // the scene file's own check of the key and the value
        applySceneSetting(probe, c.key, c.value);
      } else {
        fail("unknown command '" + op +
             "' (expected orbit, pan, zoom, set, time, wait, wait-reload, screenshot, "
             "save-scene, bench, compare or quit)");
      }
    } catch (const std::invalid_argument& e) {
      fail(op + (op == "set" ? " " + c.key : "") + ": " + e.what());
    }
    script.commands.push_back(c);
  }
  return script;
}

Script loadScript(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw ScriptError(path + ": cannot read the script");
  std::stringstream ss;
  ss << f.rdbuf();
  return parseScript(ss.str(), path);
}

}  // namespace frep::viewer
