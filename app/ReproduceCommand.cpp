// asmplan reproduce --out DIR [--simple PRODUCT] [--data DIR|none] [--max-parts N]:
// regenerates the 1990 paper's tables and figures into DIR (app/PaperReport).
#include <filesystem>
#include <fstream>
#include <iostream>

#include <unistd.h>

#include "app/Command.hpp"
#include "app/ExitCodes.hpp"
#include "app/NumberCheck.hpp"
#include "app/PaperReport.hpp"
#include "core/support/InputError.hpp"
#include "core/support/TemporaryOutput.hpp"

namespace asmplan::app {

namespace {

namespace fs = std::filesystem;

constexpr const char* kDefaultData = "../shared/data/aplan";

struct ReproduceOptions {
  std::string out, simple = "assets/products/simple", data;
  int maxParts = 15;
};

// The folder may be replaced: it does not exist, is empty, or holds a report.
void checkReplaceable(const fs::path& out) {
  if (!fs::exists(out)) return;
  if (!fs::is_directory(out)) throw InputError(out.string(), "--out", "is a file, not a folder: not replaced");
  if (fs::is_empty(out)) return;
  std::ifstream index(out / "index.md");
  std::string first;
  std::getline(index, first);
  if (first != kPaperReportMarker)
    throw InputError(out.string(), "--out",
                     "holds files that are not a report of asmplan reproduce (no index.md written by it): not replaced");
}

// Everything goes into a temporary folder beside `out`, renamed into place
// once complete: an interrupted or failed run leaves the old report as it was.
void writeReport(const fs::path& out, const PaperReportOptions& o) {
  const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
  const std::string pid = std::to_string(::getpid());
  const fs::path staging = parent / (out.filename().string() + ".partial-" + pid);
  try {
    fs::create_directories(parent);
    fs::remove_all(staging);
    fs::create_directory(staging);
  } catch (const fs::filesystem_error& e) {
    throw InputError(out.string(), "--out", "cannot write the report: " + e.code().message());
  }
  TemporaryOutput staged(staging);
  writePaperReport(staging.string(), o, std::cout);
  try {
    staged.commit([&] {
      if (fs::exists(out)) {
        const fs::path old = parent / (out.filename().string() + ".old-" + pid);
        fs::rename(out, old);
        fs::rename(staging, out);
        fs::remove_all(old);
      } else {
        fs::rename(staging, out);
      }
    });
  } catch (const fs::filesystem_error& e) {
    throw InputError(out.string(), "--out", "cannot write the report: " + e.code().message());
  }
}

}  // namespace

Command addReproduceCommand(CLI::App& app) {
  auto opts = std::make_shared<ReproduceOptions>();
  CLI::App* sub = app.add_subcommand(
      "reproduce", "regenerate the 1990 paper's tables and figures as a report: DIR/index.md and its images");
  sub->add_option("-o,--out", opts->out, "the report's folder (new, empty, or an earlier report, which is replaced)")
      ->required();
  sub->add_option("--simple", opts->simple, "the paper's simple product")->capture_default_str();
  sub->add_option("--data", opts->data,
                  "a folder of assemblies (one per subfolder) for Table V, or none (default: ../shared/data/aplan "
                  "when it exists)");
  checkNumber(sub->add_option("--max-parts", opts->maxParts, "Table I for N = 1 to this many parts")->capture_default_str(),
              1, 16, true, "N");
  return {sub, [opts]() -> int {
            PaperReportOptions o;
            o.simpleProduct = opts->simple;
            o.familyParts = opts->maxParts;
            if (opts->data.empty()) {
              if (fs::is_directory(kDefaultData))
                o.data = kDefaultData;
              else
                o.dataLeftOut = std::string("no --data folder was given and the default one, ") + kDefaultData +
                                " (the project's benchmark data, beside the repository), does not exist";
            } else if (opts->data != "none") {
              if (!fs::is_directory(opts->data))
                throw InputError(opts->data, "--data", "is not a folder of assemblies (give a folder, or none)");
              o.data = opts->data;
            }
            const fs::path out(opts->out);
            checkReplaceable(out);
            writeReport(out, o);
            std::cout << "wrote " << (out / "index.md").string() << "\n";
            return kOk;
          }};
}

}  // namespace asmplan::app
