#include "commands.h"

#include <graspkit/common/error.h>

#include <cstdio>
#include <exception>
#include <new>

int main(int argc, char** argv) {
  CLI::App app{
      "graspkit: grasp planning and mesh preprocessing on triangle meshes (metres, SPEC conventions)"};
  app.set_version_flag("--version", std::string("graspkit ") + GRASPKIT_VERSION);
  app.require_subcommand(1);
  graspkit::cli::add_inspect_command(app);
  graspkit::cli::add_repair_command(app);
  graspkit::cli::add_split_command(app);
  graspkit::cli::add_decompose_command(app);
  graspkit::cli::add_quality_command(app);
  graspkit::cli::add_plan_command(app);
  graspkit::cli::add_handover_command(app);
  graspkit::cli::add_hand_command(app);
  graspkit::cli::add_batch_command(app);
  graspkit::cli::add_export_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // help and version: 0; a usage error: 2, like any bad input
    return code == 0 ? 0 : 2;
  } catch (const graspkit::cli::ExitCode& e) {
    return e.value;
  } catch (const graspkit::Error& e) {
    // Bad input: the message names the file and the problem.
    std::fprintf(stderr, "graspkit: error: %s\n", graspkit::cli::naming_the_input(e.what()).c_str());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "graspkit: error: out of memory\n");
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "graspkit: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
