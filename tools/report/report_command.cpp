#include "tools/report/report_command.hpp"

#if !defined(_WIN32)
#include <sys/wait.h>
#endif

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "tools/report/report_page.hpp"
#include "tools/report/report_sections.hpp"
#include "tools/importer/program_path.hpp"

namespace flexarm::report {
namespace {

namespace fs = std::filesystem;

struct ReportOptions {
  std::optional<fs::path> out, scenarios;
  bool quick = false;
  int jobs = 0;
};

ReportOptions parseOptions(const std::vector<std::string>& arguments) {
  ReportOptions options;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& a = arguments[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= arguments.size()) throw Error(ErrorCode::InvalidArgument, "report: " + a + " needs a value (see 'flexarm report --help')");
      return arguments[++i];
    };
    if (a == "--quick") {
      options.quick = true;
    } else if (a == "--out" || a == "-o") {
      options.out = value();
    } else if (a == "--scenarios") {
      options.scenarios = value();
    } else if (a == "-j" || a == "--jobs" || (a.size() > 2 && a.rfind("-j", 0) == 0)) {
      const std::string text = a.size() > 2 && a[1] == 'j' ? a.substr(2) : value();
      char* end = nullptr;
      const long n = std::strtol(text.c_str(), &end, 10);
      if (end == text.c_str() || *end != '\0' || n < 1 || n > 1024)
        throw Error(ErrorCode::InvalidArgument, "report: -j '" + text + "' must be a whole number from 1 to 1024");
      options.jobs = static_cast<int>(n);
    } else {
      throw Error(ErrorCode::InvalidArgument, "report: unknown option '" + a + "' (see 'flexarm report --help')");
    }
  }
  return options;
}

#if defined(_WIN32)
// cmd.exe: double quotes (a path cannot hold one); the whole line quoted once more, as
// std::system hands it to "cmd /c".
std::string shellQuoted(const std::string& text) { return "\"" + text + "\""; }
constexpr const char* kDefaultPython = "python";
bool exitedWithSuccess(int status) { return status == 0; }
std::string systemLine(const std::string& command) { return "\"" + command + "\""; }
#else
std::string shellQuoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
// Debian's interpreter, which sees Debian's python3-matplotlib (a PATH python may not).
constexpr const char* kDefaultPython = "/usr/bin/python3";
bool exitedWithSuccess(int status) { return status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0; }
std::string systemLine(const std::string& command) { return command; }
#endif

void drawFigures(const fs::path& out) {
  const char* python = std::getenv("FLEXARM_PYTHON");
  const char* script = std::getenv("FLEXARM_REPORT_SCRIPT");
  const fs::path scriptPath = script ? fs::path(script) : importer::runningProgramData().folder / "tools" / "plot_report.py";
  if (!fs::exists(scriptPath))
    throw Error(ErrorCode::Io, "report: the plotting script " + scriptPath.string() + " is missing (set FLEXARM_REPORT_SCRIPT)");
  const std::string command = shellQuoted(python ? python : kDefaultPython) + " " + shellQuoted(scriptPath.string()) +
                              " " + shellQuoted(out.string());
  if (!exitedWithSuccess(std::system(systemLine(command).c_str())))
    throw Error(ErrorCode::Io, "report: drawing the figures failed (" + command +
                                   "; it needs Debian's python3-matplotlib: apt-get install python3-matplotlib)");
}

}  // namespace

const std::string& reportUsage() {
  static const std::string text =
      "usage: flexarm report [--out DIR] [--quick] [--scenarios DIR] [-j N]\n"
      "  Runs the studies and scenarios that set the model beside the seeds' figures and writes\n"
      "  DIR/index.html with the figures as PNG and SVG (DIR/figures) and their data (DIR/data).\n"
      "  --out DIR        the report's folder (default: report/ beside the build's scenarios;\n"
      "                   report/ in the current folder for an installed flexarm)\n"
      "  --quick          small grids and short records (a smoke test: about 10 s)\n"
      "  --scenarios DIR  the built scenarios (default: the build's scenarios/, or the installed\n"
      "                   ones in <prefix>/share/flexarm/scenarios)\n"
      "  -j N             worker threads of the studies (default: every core)\n"
      "  The figures are drawn by plot_report.py with Debian's python3 and python3-matplotlib\n"
      "  (FLEXARM_PYTHON and FLEXARM_REPORT_SCRIPT override them).\n";
  return text;
}

int runReportCommand(const std::vector<std::string>& arguments) {
  for (const std::string& a : arguments)
    if (a == "--help" || a == "-h") {
      std::fputs(reportUsage().c_str(), stdout);
      return 0;
    }
  const ReportOptions options = parseOptions(arguments);
  const auto started = std::chrono::steady_clock::now();
  ReportContext context;
  // The shipped scenarios and the plotting script come from the program's data folder (the build
  // tree, or <prefix>/share/flexarm when installed: tools/importer/program_path.hpp); an installed
  // program writes its report into the current folder, not into the read-only installed tree.
  const importer::ProgramData data = importer::runningProgramData();
  context.scenarios = options.scenarios.value_or(data.folder / "scenarios");
  if (!fs::exists(context.scenarios / "bang_bang_rig.ssd"))
    throw Error(ErrorCode::Io, "report: no scenarios in " + context.scenarios.string() + " (build them, or give --scenarios DIR)");
  context.out = options.out.value_or(data.installed ? fs::current_path() / "report" : context.scenarios.parent_path() / "report");
  context.quick = options.quick;
  context.jobs = options.jobs > 0 ? options.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  fs::create_directories(context.out / "data");
  fs::create_directories(context.out / "figures");

  ReportContent content;
  content.title = "flexarm: the model beside the seeds' figures";
  int converged = 8;
  auto step = [](const char* what) { std::fprintf(stderr, "flexarm report: %s\n", what); };
  step("frequencies (figures 2-5)");
  content.sections.push_back(frequencySection(context, converged));
  step("zeros (figure 6)");
  content.sections.push_back(zerosSection(context, converged));
  step("bang-bang response (figures 7-11)");
  content.sections.push_back(bangBangSection(context, converged));
  step("rig signals and spectra (figures 13-14)");
  content.sections.push_back(rigSpectraSection(context));
  step("the gap to the rig");
  content.sections.push_back(rigGapSection(context));
  step("controller moves");
  content.sections.push_back(controllerSection(context));
  step("robustness maps");
  content.sections.push_back(robustnessSection(context));
  step("the two-link arm");
  content.sections.push_back(twoLinkSection(context));

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  content.notes.push_back(std::string("Made by `flexarm report") + (context.quick ? " --quick" : "") + "` in " +
                          roundedNumber(seconds, 3) + " s of studies and runs with " + std::to_string(context.jobs) +
                          " worker thread(s)" + (context.quick ? ", on the small grids of --quick." : ".") +
                          " Every figure says which seed figure it corresponds to and the command that regenerates "
                          "its data (paths relative to the folder the report was made in); SI units in the data, "
                          "degrees, millimetres and grams on the axes.");
  {
    std::ofstream manifest(context.out / "figures.json");
    manifest << figureManifestJson(content);
    if (!manifest) throw Error(ErrorCode::Io, "report: cannot write " + (context.out / "figures.json").string());
  }
  step("drawing the figures");
  drawFigures(context.out);
  std::ofstream page(context.out / "index.html");
  page << reportPageHtml(content);
  if (!page) throw Error(ErrorCode::Io, "report: cannot write " + (context.out / "index.html").string());
  std::size_t figures = 0;
  for (const Section& s : content.sections) figures += s.figures.size();
  std::printf("wrote %s: %zu figures (PNG and SVG in %s), data in %s\n", (context.out / "index.html").string().c_str(), figures,
              (context.out / "figures").string().c_str(), (context.out / "data").string().c_str());
  return 0;
}

}  // namespace flexarm::report
