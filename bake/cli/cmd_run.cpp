// `bake run SCENE.yaml -o OUTDIR`: simulate + render + preview in one command:
// OUTDIR/clip.h5 (+ clip.xmf), OUTDIR/atlas/, OUTDIR/preview.mp4 (+ preview-contact-sheet.png).
#include <filesystem>
#include <iostream>
#include <memory>
#include <system_error>

#include "atlas/diagnostics.hpp"
#include "atlas/exit_codes.hpp"
#include "atlas/staged_path.hpp"
#include "bake/cli/command.hpp"
#include "bake/cli/simulate.hpp"
#include "bake/render/render_job.hpp"

namespace np::bake {

void add_run_command(CLI::App& app, CommonOptions& common, CommandTable& table) {
  struct Args {
    std::string scene;
    std::string out;
    bool resume = false;
    int threads = 0;
    int frame_size_px = 0;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "run", "Simulate a scene and render it: OUTDIR/clip.h5, OUTDIR/atlas/ and OUTDIR/preview.mp4");
  sub->add_option("scene", args->scene, "The scene YAML file")->required();
  sub->add_option("-o,--out", args->out, "Output directory (created if missing)")->required();
  sub->add_flag("--resume", args->resume, "Continue the partial clip a killed 'bake run' left in OUTDIR");
  sub->add_option("--threads", args->threads, "Worker threads (default: all; output is identical for any value)");
  CLI::Option* frame_size_opt = sub->add_option("--frame-size", args->frame_size_px,
                                                "Atlas frame size in px (default: the scene's render.frame_size_px)");
  add_common_options(*sub, common);
  table[sub] = [args, &common, frame_size_opt] {
    namespace fs = std::filesystem;
    const fs::path out = fs::absolute(args->out);
    std::error_code ec;
    bool created = false;
    if (!fs::is_directory(out, ec)) {
      require_writable_parent(out);
      fs::create_directory(out, ec);
      if (ec) fail_io(args->out, "cannot create the output directory: " + ec.message(), "check permissions");
      created = true;
    }
    // A directory this run created and left empty (it failed before writing anything) goes again.
    struct RemoveIfEmpty {
      fs::path dir;
      bool armed;
      ~RemoveIfEmpty() {
        std::error_code e;
        if (armed && fs::is_empty(dir, e)) fs::remove(dir, e);
      }
    } cleanup{out, created};
    // Check render arguments before a long simulation, not after it.
    if (frame_size_opt->count() > 0 && (args->frame_size_px <= 0 || args->frame_size_px % 2 != 0 ||
                                        args->frame_size_px > 4096)) {
      fail_input("", "--frame-size", "frame size " + std::to_string(args->frame_size_px) +
                                         " px is not a positive even number of at most 4096",
                 "give an even number of pixels such as 256");
    }
    SimulateArgs sim;
    sim.scene = args->scene;
    sim.out = (out / "clip.h5").string();
    sim.resume = args->resume;
    sim.threads = args->threads;
    const int rc = run_simulate(sim, common);
    if (rc != to_int(ExitCode::kOk)) return rc;

    render::RenderJob job;
    job.clip = sim.out;
    job.out = (out / "atlas").string();
    if (frame_size_opt->count() > 0) job.frame_size_px = args->frame_size_px;
    job.threads = args->threads;
    job.preview = (out / "preview.mp4").string();
    render::run_render(job, common.progress_mode(), common.quiet, std::cout);
    return to_int(ExitCode::kOk);
  };
}

}  // namespace np::bake
