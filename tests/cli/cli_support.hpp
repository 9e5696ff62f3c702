#pragma once
// What the CLI tests share: running the program (or a shell script around it) and reading its
// output and exit status.

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace ms::test {

struct Result {
  int status = -1;
  std::string out;
};

/// Runs a shell command line and returns its stdout and exit status.
inline Result capture(const std::string& cmd) {
  Result r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe))
    r.out.append(buf.data(), n);
  const int st = ::pclose(pipe);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

/// Runs the CLI with `args` (shell words); stderr is folded into out when `withStderr`.
inline Result run(const std::string& args, bool withStderr = false) {
  return capture(std::string("'") + MS_CLI + "' " + args + (withStderr ? " 2>&1" : " 2>/dev/null"));
}

/// Runs a shell script (with $CLI set to the program) and returns its output and status.
inline Result shell(const std::string& script) {
  return capture("CLI='" + std::string(MS_CLI) + "' sh -c '" + script + "' 2>&1");
}

} // namespace ms::test
