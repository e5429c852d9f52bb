// isoskin-cli: the engine, headless. Parses arguments, runs one subcommand, maps errors to
// exit codes (0 success, 1 input or processing error, 2 usage error, 128 + the signal when
// Ctrl-C or SIGTERM stopped it).

#include <cstdio>
#include <exception>

#include "cli_inputs.h"
#include "commands.h"
#include "isoskin/base/error.h"
#include "progress_line.h"

int main(int argc, char** argv) {
  using namespace isoskin::cli;
  CLI::App app{"isoskin-cli: implicit skinning of rigged characters, headless"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "isoskin-cli 0.1.0");
  addImportLimitOptions(app);
  const Command info = addInfoCommand(app);
  const Command deform = addDeformCommand(app);
  const Command bake = addBakeCommand(app);
  const Command isosurface = addIsosurfaceCommand(app);
  const Command diagnose = addDiagnoseCommand(app);
  const Command compare = addCompareCommand(app);
  const Command render = addRenderCommand(app);
  const Command plot = addPlotCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kUsageError;
  }
  try {
    if (app.got_subcommand("info")) return info();
    if (app.got_subcommand("deform")) return deform();
    if (app.got_subcommand("bake")) return bake();
    if (app.got_subcommand("isosurface")) return isosurface();
    if (app.got_subcommand("diagnose")) return diagnose();
    if (app.got_subcommand("compare")) return compare();
    if (app.got_subcommand("render")) return render();
    if (app.got_subcommand("plot")) return plot();
  } catch (const isoskin::Cancelled&) {
    const int sig = ProgressLine::interruptedBy();
    return sig != 0 ? 128 + sig : kInputError;
  } catch (const isoskin::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kInputError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kInputError;
  }
  return kUsageError;
}
