// Every command-line tool against malformed input (issue 15): the corpus in test/data/bad/
// (expect.tsv: file, tools, a piece of the message that names the field; the large files are
// made by make_corpus.py --large in a temporary directory), files over a size limit, /dev/zero, a
// directory, a missing file, and bad command lines. Each run is under a 4 GB address-space limit
// (ulimit -v) and a 60 s time-out (times DTPP_TEST_TIME_SCALE); each must exit 2 with a one-line
// message naming the field, never crash, hang or end in std::bad_alloc.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::map<std::string, std::string> kTools = {{"dtpp_policy", DTPP_POLICY_EXE},
                                                   {"dtpp_run", DTPP_RUN_EXE},
                                                   {"dtpp_allocate", DTPP_ALLOCATE_EXE},
                                                   {"dtpp_render", DTPP_RENDER_EXE}};
const std::string kData = std::string(DTPP_SOURCE_DIR) + "/test/data";

double timeScale() {
  const char* s = std::getenv("DTPP_TEST_TIME_SCALE");
  const double v = s ? std::atof(s) : 1.0;
  return v > 0.0 ? v : 1.0;
}

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct ToolRun {
  int status = -1;     // exit status, or 128 + signal
  std::string output;  // stderr and stdout
};

// Runs `command` (already quoted) under the memory limit and the time-out.
ToolRun runLimited(const std::string& command) {
  const int seconds = static_cast<int>(60 * timeScale());
  const std::string full =
      "ulimit -v 4000000; timeout -s KILL " + std::to_string(seconds) + " " + command + " 2>&1";
  ToolRun r;
  FILE* pipe = popen(("bash -c " + quote(full)).c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0)
    if (r.output.size() < 100000) r.output.append(buf.data(), n);
  const int st = pclose(pipe);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}

// The command line that feeds `file` to `tool` (as the scenario, instance or trace it reads).
std::string commandFor(const std::string& tool, const std::string& kind, const std::string& file,
                       const std::string& out_dir) {
  const std::string exe = quote(kTools.at(tool));
  if (tool == "dtpp_allocate") return exe + " --instance " + quote(file);
  if (tool == "dtpp_policy") return exe + " --scenario " + quote(file);
  if (tool == "dtpp_run") return exe + " --quiet --steps 3 --scenario " + quote(file);
  const std::string png = quote(out_dir + "/out.png");
  if (kind == "trace")
    return exe + " --width 64 --height 48 --supersample 1 --scenario " +
           quote(kData + "/render/two_robots.yaml") + " --trace " + quote(file) + " -o " + png;
  return exe + " --width 64 --height 48 --supersample 1 --scenario " + quote(file) + " -o " + png;
}

std::vector<std::string> toolsReading(const std::string& kind) {
  if (kind == "instance") return {"dtpp_allocate"};
  if (kind == "trace") return {"dtpp_render"};
  return {"dtpp_policy", "dtpp_run", "dtpp_render"};
}

struct Case {
  std::string tool, command, expect, label;
};

std::vector<Case> corpusCases(const std::string& dir, const std::string& out_dir) {
  std::vector<Case> cases;
  std::ifstream in(dir + "/expect.tsv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream fields(line);
    std::string path, tools, expect;
    std::getline(fields, path, '\t');
    std::getline(fields, tools, '\t');
    std::getline(fields, expect);
    const std::string kind = path.substr(0, path.find('/'));
    std::vector<std::string> chosen;
    if (tools == "*") {
      chosen = toolsReading(kind);
    } else {
      std::stringstream list(tools);
      std::string t;
      while (std::getline(list, t, ',')) chosen.push_back(t);
    }
    for (const std::string& tool : chosen)
      cases.push_back(
          {tool, commandFor(tool, kind, dir + "/" + path, out_dir), expect, tool + " " + path});
  }
  return cases;
}

void expectClearError(const Case& c) {
  const ToolRun r = runLimited(c.command);
  EXPECT_EQ(r.status, 2) << c.label << "\n" << r.output;
  EXPECT_NE(r.output.find(c.expect), std::string::npos)
      << c.label << ": the message does not name '" << c.expect << "':\n"
      << r.output;
  EXPECT_EQ(r.output.find("bad_alloc"), std::string::npos) << c.label << "\n" << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << c.label << "\n" << r.output;
  // One line (CLI11 may add its usage hint on the same line only).
  EXPECT_LE(std::count(r.output.begin(), r.output.end(), '\n'), 1) << c.label << "\n" << r.output;
}

class BadInputs : public testing::Test {
 protected:
  void SetUp() override {
    tmp_ = fs::temp_directory_path() / ("dtpp_bad_inputs_" + std::to_string(::getpid()));
    fs::create_directories(tmp_);
  }
  void TearDown() override { fs::remove_all(tmp_); }
  fs::path tmp_;
};

TEST_F(BadInputs, CorpusGivesExit2AndNamesTheField) {
  const std::string dir = kData + "/bad";
  const std::vector<Case> cases = corpusCases(dir, tmp_.string());
  ASSERT_GE(cases.size(), 100u) << dir << "/expect.tsv";
  for (const Case& c : cases) expectClearError(c);
}

TEST_F(BadInputs, LargeGeneratedInputs) {
  const std::string large = (tmp_ / "large").string();
  ASSERT_EQ(std::system(("python3 " + quote(kData + "/bad/make_corpus.py") + " --large " +
                         quote(large) + " > /dev/null")
                            .c_str()),
            0);
  const std::vector<Case> cases = corpusCases(large, tmp_.string());
  ASSERT_GE(cases.size(), 10u);
  for (const Case& c : cases) expectClearError(c);
}

TEST_F(BadInputs, HugeFilesDevicesDirectoriesAndMissingFiles) {
  // Sparse files just over the limits and of 1 GiB: refused by size before a byte is read.
  const std::map<std::string, std::string> sizes = {
      {"scenario", "1G"},      {"instance", "1G"},      {"trace", "1G"},
      {"scenario_17M", "17M"}, {"instance_65M", "65M"}, {"trace_257M", "257M"}};
  for (const auto& [name, size] : sizes) {
    const std::string file = (tmp_ / (name + ".big")).string();
    ASSERT_EQ(std::system(("truncate -s " + size + " " + quote(file)).c_str()), 0);
    const std::string kind = name.substr(0, name.find('_'));
    for (const std::string& tool : toolsReading(kind))
      expectClearError({tool, commandFor(tool, kind, file, tmp_.string()), "larger than the limit",
                        tool + " " + name});
  }
  for (const std::string kind : {"scenario", "instance", "trace"})
    for (const std::string& tool : toolsReading(kind)) {
      expectClearError({tool, commandFor(tool, kind, "/dev/zero", tmp_.string()),
                        "larger than the limit", tool + " /dev/zero"});
      expectClearError({tool, commandFor(tool, kind, tmp_.string(), tmp_.string()),
                        "is a directory", tool + " a directory"});
      expectClearError({tool, commandFor(tool, kind, (tmp_ / "missing").string(), tmp_.string()),
                        "cannot open", tool + " a missing file"});
    }
}

// A bad command line exits 2 like bad input (not CLI11's 105, 106, ...).
TEST_F(BadInputs, BadCommandLinesExit2) {
  const std::string scenario = quote(kData + "/render/two_robots.yaml");
  const std::string instance = quote(kData + "/allocation/paper_factor_graph.json");
  const std::string png = quote((tmp_ / "x.png").string());
  const std::vector<std::pair<std::string, std::string>> lines = {
      {"dtpp_policy", ""},
      {"dtpp_policy", "--scenario"},
      {"dtpp_policy", "--scenario " + scenario + " --frobnicate"},
      {"dtpp_policy", "--scenario " + scenario + " --task abc"},
      {"dtpp_policy", "--scenario " + scenario + " --max-memory 0"},
      {"dtpp_policy", "--scenario " + scenario + " --task 99"},
      {"dtpp_policy", "--scenario " + scenario + " extra"},
      {"dtpp_run", ""},
      {"dtpp_run", "--scenario " + scenario + " --steps -5"},
      {"dtpp_run", "--scenario " + scenario + " --steps 2000000"},
      {"dtpp_run", "--scenario " + scenario + " --steps abc"},
      {"dtpp_run", "--scenario " + scenario + " --seed -1"},
      {"dtpp_run", "--scenario " + scenario + " --allocator foo"},
      {"dtpp_run", "--scenario " + scenario + " --unknown"},
      {"dtpp_run", "--scenario " + scenario + " --trace /nonexistent/dir/t.jsonl"},
      {"dtpp_allocate", ""},
      {"dtpp_allocate", "--instance " + instance + " --solver foo"},
      {"dtpp_allocate", "--instance " + instance + " --damping 2"},
      {"dtpp_allocate", "--instance " + instance + " --max-iterations 0"},
      {"dtpp_allocate", "--instance " + instance + " --max-candidates 1000"},
      {"dtpp_allocate", "--instance " + instance + " --bogus"},
      {"dtpp_render", ""},
      {"dtpp_render", "--scenario " + scenario},
      {"dtpp_render", "--scenario " + scenario + " -o " + png + " --view sideways"},
      {"dtpp_render", "--scenario " + scenario + " -o " + png + " --supersample 9"},
      {"dtpp_render", "--scenario " + scenario + " -o " + png + " --width 0"},
      {"dtpp_render", "--scenario " + scenario + " -o " + png + " --width abc"},
      {"dtpp_render",
       "--scenario " + scenario + " -o " + png + " --width 8192 --height 8192 --supersample 4"},
      {"dtpp_render", "--scenario " + scenario + " --trace " +
                          quote(kData + "/render/two_robots.jsonl") + " -o " + png +
                          " --width 4096 --height 4096 --supersample 1 --sheet " +
                          "0,1,2,3,4,5,6,7,0,1,2,3,4,5,6,7,0,1,2,3,4,5,6,7,0,1,2,3,4,5,6,7"},
      {"dtpp_render", "--scenario " + scenario + " -o " + png + " --range 5:1"},
      {"dtpp_render", "--scenario " + scenario + " -o " + png + " --step abc"},
      {"dtpp_render", "--scenario " + scenario + " -o " + png + " --focus x"},
      {"dtpp_render", "--scenario " + scenario + " -o " + png + " --step 1 --sheet 1,2"},
      {"dtpp_render", "--scenario " + scenario + " -o " + png + " --theme neon"},
  };
  for (const auto& [tool, args] : lines) {
    const ToolRun r = runLimited(quote(kTools.at(tool)) + " " + args);
    EXPECT_EQ(r.status, 2) << tool << " " << args << "\n" << r.output;
    EXPECT_NE(r.output.find(tool + ": "), std::string::npos) << tool << " " << args << "\n"
                                                             << r.output;
  }
  // --help still exits 0.
  for (const auto& [tool, exe] : kTools) EXPECT_EQ(runLimited(quote(exe) + " --help").status, 0);
}

}  // namespace
