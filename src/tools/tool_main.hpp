#pragma once
// What every dtpp command-line tool does around its work (README, "Limits and exit codes"):
// a bad command line exits 2 like bad input, and every exception reaching main becomes one line
// on stderr ("TOOL: ...") and a documented exit status:
//   0 done; 2 bad command line or bad input (file, field, value named); 3 out of memory despite
//   the input limits; 1 anything else (a bug: please report it).

#include <yaml-cpp/exceptions.h>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <functional>
#include <new>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "dtpp/core/error.hpp"

namespace dtpp::tool {

inline constexpr int kExitBadInput = 2;
inline constexpr int kExitOutOfMemory = 3;
inline constexpr int kExitInternal = 1;

/// Parses the command line. Returns nullopt to go on, or the status to exit with: 0 after --help,
/// 2 for a missing or unknown option or a bad value (CLI11's own codes are not used).
inline std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv, const char* name) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    app.exit(e);
    return 0;
  } catch (const CLI::CallForAllHelp& e) {
    app.exit(e);
    return 0;
  } catch (const CLI::CallForVersion& e) {
    app.exit(e);
    return 0;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: command line: %s (see %s --help)\n", name, e.what(), name);
    return kExitBadInput;
  }
  return std::nullopt;
}

/// Runs `body` (which returns the exit status) and turns every exception into one line on stderr
/// and the documented status.
inline int runGuarded(const char* name, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return kExitBadInput;
  } catch (const YAML::Exception& e) {
    std::fprintf(stderr, "%s: not valid YAML: %s\n", name, e.what());
    return kExitBadInput;
  } catch (const nlohmann::json::exception& e) {
    std::fprintf(stderr, "%s: not valid JSON: %s\n", name, e.what());
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "%s: out of memory: the input needs more memory than this process may use "
                 "(see the limits in README)\n",
                 name);
    return kExitOutOfMemory;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", name, e.what());
    return kExitInternal;
  } catch (...) {
    std::fprintf(stderr, "%s: internal error: unknown exception\n", name);
    return kExitInternal;
  }
}

}  // namespace dtpp::tool
