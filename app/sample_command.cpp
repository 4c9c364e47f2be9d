// `cellbreak sample`: generate one sample (meshes/) and write sample.json + sample.vtp.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/sample_generator.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "cellbreak/meshes/sample_validation.hpp"
#include "cellbreak/meshes/vtk_output.hpp"
#include "commands.hpp"

namespace cellbreak::app {

namespace {

struct SampleOptions {
  meshes::GeneratorParameters parameters;
  std::string output = "sample.json";
};

}  // namespace

void add_sample_command(CLI::App& app, int& status) {
  auto options = std::make_shared<SampleOptions>();
  meshes::GeneratorParameters& p = options->parameters;
  CLI::App* cmd = app.add_subcommand(
      "sample", "Generate an anisotropic centroidal-Voronoi disk: sample.json and sample.vtp");
  cmd->add_option("--eta", p.eta, "Target inherent anisotropy eta = mean(L)/mean(h), 1..10")
      ->capture_default_str();
  cmd->add_option("--config", p.configuration, "Configuration index (part of the seed)")
      ->capture_default_str();
  cmd->add_option("--theta", p.theta_deg,
                  "Loading angle theta in degrees (0: long axes along the load)")
      ->capture_default_str();
  cmd->add_option("--cells", p.n_reference, "Reference cell count N0 of the eta = 1 sample")
      ->capture_default_str();
  cmd->add_option("--diameter", p.diameter, "Disk diameter d, m")->capture_default_str();
  cmd->add_option("--lloyd", p.lloyd_iterations, "Lloyd iterations of the centroidal tessellation")
      ->capture_default_str();
  cmd->add_option("--boundary-segments", p.boundary_segments,
                  "Sides of the polygon approximating the disk boundary")
      ->capture_default_str();
  cmd->add_option("--seed", p.seed, "Random seed")->capture_default_str();
  meshes::Material& m = p.material;
  cmd->add_option("--law", m.law, "Bond law: plateau or mohr-brittle")->capture_default_str();
  cmd->add_option("--cn", m.cn, "Normal bond strength Cn, Pa")->capture_default_str();
  cmd->add_option("--ct", m.ct, "Tangential bond strength Ct, Pa")->capture_default_str();
  cmd->add_option("--gamma", m.gamma, "Surface energy gamma, J/m^2 (Gc = 2 gamma)")
      ->capture_default_str();
  cmd->add_option("--mu", m.mu, "Friction coefficient after rupture")->capture_default_str();
  cmd->add_option("--density", m.density, "Cell density, kg/m^3")->capture_default_str();
  cmd->add_option("--young", m.young, "FEM bulk Young's modulus E, Pa")->capture_default_str();
  cmd->add_option("--poisson", m.poisson, "FEM bulk Poisson ratio")->capture_default_str();
  meshes::Loading& l = p.loading;
  cmd->add_option("--load-increment", l.load_increment,
                  "DEM load increment per step, in units of Cn*d")
      ->capture_default_str();
  cmd->add_option("--time-step", l.time_step, "DEM time step, s")->capture_default_str();
  cmd->add_option("--platen-friction", l.platen_friction, "Cell-platen friction coefficient")
      ->capture_default_str();
  cmd->add_option("-o,--output", options->output,
                  "Output sample file (the .vtp is written beside it)")
      ->capture_default_str();

  cmd->callback([options, &status] {
    const meshes::GeneratorParameters& params = options->parameters;
    meshes::validate_material(params.material, "command line");
    const meshes::Sample sample = meshes::generate_sample(params);
    meshes::validate_sample(sample, "generated sample");
    const std::filesystem::path json_path = options->output;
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
