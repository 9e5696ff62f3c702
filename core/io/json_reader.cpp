#include "io/json_reader.hpp"

#include <set>
#include <vector>

namespace ms::io {
namespace {

std::string position(const std::string& text, std::size_t byte) {
  int line = 1, col = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return std::to_string(line) + ":" + std::to_string(col);
}

/// Fails on nesting deeper than kMaxNestingDepth, before any parser recurses or allocates.
void checkNesting(const std::string& text, const std::string& sourceName) {
  int depth = 0;
  bool inString = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        inString = false;
      continue;
    }
    if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxNestingDepth)
        throw ProjectError(sourceName + ":" + position(text, i), "",
                           "arrays and objects are nested more than " +
                               std::to_string(kMaxNestingDepth) + " deep");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

/// Where the parser is, for the path of a duplicate key.
struct Frame {
  bool array = false;
  long index = -1;     // arrays: the element being read
  std::string key;     // objects: the key being read
  std::set<std::string> keys;
};

std::string pathOf(const std::vector<Frame>& frames) {
  std::string path;
  for (const Frame& f : frames) {
    if (f.array) {
      if (f.index >= 0) path += "[" + std::to_string(f.index) + "]";
    } else if (!f.key.empty()) {
      path += (path.empty() ? "" : ".") + f.key;
    }
  }
  return path;
}

} // namespace

json parseJson(const std::string& text, const std::string& sourceName) {
  if (text.size() > kMaxFileBytes)
    throw ProjectError(sourceName, "",
                       "is " + std::to_string(text.size()) + " bytes; at most " +
                           std::to_string(kMaxFileBytes) + " are read");
  checkNesting(text, sourceName);
  std::vector<Frame> frames;
  auto element = [&] {
    if (!frames.empty() && frames.back().array) ++frames.back().index;
  };
  const json::parser_callback_t track = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
    case json::parse_event_t::object_start:
      element();
      frames.push_back({});
      break;
    case json::parse_event_t::array_start:
      element();
      frames.emplace_back();
      frames.back().array = true;
      break;
    case json::parse_event_t::key: {
      Frame& f = frames.back();
      f.key = parsed.get<std::string>();
      if (!f.keys.insert(f.key).second)
        throw ProjectError(sourceName, pathOf(frames),
                           "the key '" + f.key + "' appears twice in this object");
      break;
    }
    case json::parse_event_t::value: element(); break;
    case json::parse_event_t::object_end:
    case json::parse_event_t::array_end:
      if (!frames.empty()) frames.pop_back();
      break;
    }
    return true;
  };
  try {
    return json::parse(text, track);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const auto pos = what.find("parse error");
    throw ProjectError(sourceName + ":" + position(text, e.byte == 0 ? 0 : e.byte - 1), "",
                       "invalid JSON (" + (pos == std::string::npos ? what : what.substr(pos)) +
                           ")");
  } catch (const json::out_of_range& e) {
    // A number beyond the range of a double, e.g. 1e309.
    std::string what = e.what();
    const auto pos = what.find("number overflow");
    throw ProjectError(sourceName, pathOf(frames),
                       (pos == std::string::npos ? what : what.substr(pos)) +
                           ": a number beyond the range of a double (about 1.8e308)");
  } catch (const json::exception& e) {
    throw ProjectError(sourceName, pathOf(frames), std::string("invalid JSON (") + e.what() + ")");
  }
}

} // namespace ms::io
