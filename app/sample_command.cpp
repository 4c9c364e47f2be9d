// `cellbreak sample`: generate one sample (meshes/) and write sample.json + sample.vtp.
// Every option is bound to GeneratorParameters (its defaults are the struct's) and carries
// the quantity's range from quantity_range.hpp.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/quantity_range.hpp"
#include "cellbreak/meshes/sample_generator.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "cellbreak/meshes/sample_validation.hpp"
#include "cellbreak/meshes/vtk_output.hpp"
#include "commands.hpp"
#include "numeric_option.hpp"
#include "run_directory.hpp"

namespace cellbreak::app {

namespace {

struct SampleOptions {
  meshes::GeneratorParameters parameters;
  std::string output = "sample.json";
  bool dry_run = false;
};

}  // namespace

void add_sample_command(CLI::App& app, int& status) {
  namespace r = meshes::ranges;
  auto options = std::make_shared<SampleOptions>();
  meshes::GeneratorParameters& p = options->parameters;
  CLI::App* cmd = app.add_subcommand(
      "sample", "Generate an anisotropic centroidal-Voronoi disk: sample.json and sample.vtp");
  add_quantity(cmd, "--eta", p.eta, "Target inherent anisotropy eta = mean(L)/mean(h)", r::eta)
      ->capture_default_str();
  add_quantity(cmd, "--config", p.configuration, "Configuration index (part of the seed)",
               r::configuration)
      ->capture_default_str();
  add_quantity(cmd, "--theta", p.theta_deg,
               "Loading angle theta in degrees (0: long axes along the load)", r::theta_deg)
      ->capture_default_str();
  add_quantity(cmd, "--cells", p.n_reference, "Reference cell count N0 of the eta = 1 sample",
               r::n_reference)
      ->capture_default_str();
  add_quantity(cmd, "--diameter", p.diameter, "Disk diameter d, m", r::diameter)
      ->capture_default_str();
  add_quantity(cmd, "--lloyd", p.lloyd_iterations,
               "Lloyd iterations of the centroidal tessellation", r::lloyd_iterations)
      ->capture_default_str();
  add_quantity(cmd, "--boundary-segments", p.boundary_segments,
               "Sides of the polygon approximating the disk boundary", r::boundary_segments)
      ->capture_default_str();
  add_quantity(cmd, "--seed", p.seed, "Random seed", r::seed)->capture_default_str();
  meshes::Material& m = p.material;
  cmd->add_option("--law", m.law, "Bond law: plateau or mohr-brittle")->capture_default_str();
  add_quantity(cmd, "--cn", m.cn, "Normal bond strength Cn, Pa", r::cn)->capture_default_str();
  add_quantity(cmd, "--ct", m.ct, "Tangential bond strength Ct, Pa", r::ct)->capture_default_str();
  add_quantity(cmd, "--gamma", m.gamma, "Surface energy gamma, J/m^2 (Gc = 2 gamma)", r::gamma)
      ->capture_default_str();
  add_quantity(cmd, "--mu", m.mu, "Friction coefficient after rupture", r::friction)
      ->capture_default_str();
  add_quantity(cmd, "--density", m.density, "Cell density, kg/m^3", r::density)
      ->capture_default_str();
  add_quantity(cmd, "--young", m.young, "FEM bulk Young's modulus E, Pa", r::young)
      ->capture_default_str();
  add_quantity(cmd, "--poisson", m.poisson, "FEM bulk Poisson ratio", r::poisson)
      ->capture_default_str();
  meshes::Loading& l = p.loading;
  add_quantity(cmd, "--load-increment", l.load_increment,
               "DEM load increment per step, in units of Cn*d", r::load_increment)
      ->capture_default_str();
  add_quantity(cmd, "--time-step", l.time_step, "DEM time step, s", r::time_step)
      ->capture_default_str();
  add_quantity(cmd, "--platen-friction", l.platen_friction, "Cell-platen friction coefficient",
               r::friction)
      ->capture_default_str();
  cmd->add_option("-o,--output", options->output,
                  "Output sample file (the .vtp is written beside it)")
      ->capture_default_str();
  cmd->add_flag("--dry-run", options->dry_run,
                "Check every option and exit (0 or 2) without generating or writing anything");

  cmd->callback([options, &status] {
    const meshes::GeneratorParameters& params = options->parameters;
    meshes::validate_generator_parameters(params, "cellbreak sample");
    const std::filesystem::path json_path = options->output;
    if (json_path.extension() == ".vtp") {  // the .vtp beside it would replace it
      throw InputError("-o: " + json_path.string() +
                       ": names a .vtp; the sample file is JSON and its .vtp is written beside it");
    }
    check_output_file(json_path, "-o", options->dry_run);
    if (options->dry_run) {
      status = 0;
      return;
    }
    const meshes::Sample sample = meshes::generate_sample(params);
    meshes::validate_sample(sample, "generated sample");
    std::filesystem::path vtp_path = json_path;
    vtp_path.replace_extension(".vtp");
    meshes::write_sample(sample, json_path);
    meshes::write_sample_vtp(sample, vtp_path);
    const meshes::Generation& g = sample.generation;
    std::printf(
        "cellbreak sample: %s (%zu cells, %zu bonds, eta %.4f for target %.4f, stretch %.4f, "
        "bond length %.6g m vs reference %.6g m) and %s\n",
        json_path.string().c_str(), sample.cells.size(), sample.bonds.size(), g.eta_measured,
        g.eta_target, g.stretch, g.total_bond_length, g.reference_bond_length,
        vtp_path.string().c_str());
    status = 0;
  });
}

}  // namespace cellbreak::app
