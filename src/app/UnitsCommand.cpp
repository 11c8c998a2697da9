// clogsim units: the experiment's scales (shear rate, residence time,
// Stokes-Einstein D, Peclet and Reynolds numbers, tau_D) and, with the
// simulated D, the seconds per t0 that put a run in physical hours.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <optional>

#include "app/Command.h"
#include "app/NumberOptions.h"
#include "core/Errors.h"
#include "study/PhysicalUnits.h"
#include "study/UnitsReport.h"

namespace clogsim {
namespace {

struct UnitsOptions {
  std::string flowRate = "5", depth = "50", width = "500", length = "100", radius = "3", viscosity = "1e-3",
              temperature = "298", density = "1000";
  std::string diffusion, radiusSim = "1.5", dtMd = "0.01", steps = "1e7", writeUnits;
  bool json = false, csv = false, measured = false;
};

int runUnits(const UnitsOptions& o) {
  study::ExperimentInputs in;
  in.flowRate = numberOption("--flow-rate", o.flowRate, "uL/min", true) * 1e-9 / 60.0;
  in.slotDepth = numberOption("--depth", o.depth, "um", true) * 1e-6;
  in.slotWidth = numberOption("--width", o.width, "um", true) * 1e-6;
  in.length = numberOption("--length", o.length, "mm", true) * 1e-3;
  in.colloidRadius = numberOption("--radius", o.radius, "um", true) * 1e-6;
  in.viscosity = numberOption("--viscosity", o.viscosity, "Pa s", true);
  in.temperature = numberOption("--temperature", o.temperature, "K", true);
  in.density = numberOption("--density", o.density, "kg/m^3", true);
  study::RunLength runLength;
  runLength.dtMd = numberOption("--dt-md", o.dtMd, "t0", true);
  runLength.steps = numberOption("--steps", o.steps, "MD steps", true);
  const double rSim = numberOption("--radius-sim", o.radiusSim, "a0", true);
  std::optional<study::TimeMapping> mapping;
  if (!o.diffusion.empty())
    mapping = study::TimeMapping::fromDiffusion(numberOption("--diffusion", o.diffusion, "a0^2/t0", true),
                                                rSim, study::computeScales(in).diffusionTime,
                                                o.measured ? "measured VACF" : "given");
  if (!o.writeUnits.empty() && !mapping)
    throw ConfigError("--write-units needs --diffusion (the simulated D)");
  const std::vector<study::UnitsRow> rows = study::unitsRows(in, mapping, runLength);
  if (!o.writeUnits.empty()) mapping->writeFile(o.writeUnits);
  const std::string text = o.json  ? study::formatJson(rows)
                           : o.csv ? study::formatCsv(rows)
                                   : study::formatText(rows);
  std::fputs(text.c_str(), stdout);
  return 0;
}

class UnitsCommand : public Command {
 public:
  explicit UnitsCommand(CLI::App& app) {
      cmd_ = app.add_subcommand(
        "units",
        "the experiment's scales and, with --diffusion, seconds per t0 (docs/MODEL.md)");
    cmd_->add_option("--flow-rate", o_.flowRate, "flow rate Q, uL/min")->capture_default_str()
        ->type_name("NUMBER");
    cmd_->add_option("--depth", o_.depth, "slot depth 2a, um")->capture_default_str()
        ->type_name("NUMBER");
    cmd_->add_option("--width", o_.width, "slot width 2b, um")->capture_default_str()
        ->type_name("NUMBER");
    cmd_->add_option("--length", o_.length, "capillary length, mm")->capture_default_str()
        ->type_name("NUMBER");
    cmd_->add_option("--radius", o_.radius, "colloid radius R, um")->capture_default_str()
        ->type_name("NUMBER");
    cmd_->add_option("--viscosity", o_.viscosity, "solvent viscosity eta, Pa s")
        ->capture_default_str()
        ->type_name("NUMBER");
    cmd_->add_option("--temperature", o_.temperature, "temperature T, K")->capture_default_str()
        ->type_name("NUMBER");
    cmd_->add_option("--density", o_.density, "solvent density rho, kg/m^3")->capture_default_str()
        ->type_name("NUMBER");
    cmd_->add_option(
        "--diffusion", o_.diffusion,
        "simulated colloid self-diffusion D_sim, a0^2/t0 (clogsim measure vacf): adds the time mapping")
        ->type_name("NUMBER");
    cmd_->add_option("--radius-sim", o_.radiusSim, "simulated colloid radius, a0")
        ->capture_default_str()
        ->type_name("NUMBER");
    cmd_->add_option("--dt-md", o_.dtMd, "MD time step, t0")->capture_default_str()
        ->type_name("NUMBER");
    cmd_->add_option("--steps", o_.steps, "MD steps of a run, for its duration in hours")
        ->capture_default_str()
        ->type_name("NUMBER");
    cmd_->add_flag("--measured", o_.measured,
                       "D_sim was measured from the VACF (recorded as the source)");
    cmd_->add_option("--write-units", o_.writeUnits,
                         "also write the time mapping to this units.toml (needs --diffusion)");
    CLI::Option* unitsJson = cmd_->add_flag("--json", o_.json, "print JSON instead of a table");
    cmd_->add_flag("--csv", o_.csv, "print CSV instead of a table")->excludes(unitsJson);
  }
  bool chosen() const override { return cmd_->parsed(); }
  int run() override { return runUnits(o_); }

 private:
  CLI::App* cmd_;
  UnitsOptions o_;
};

}  // namespace

std::unique_ptr<Command> makeUnitsCommand(CLI::App& app) { return std::make_unique<UnitsCommand>(app); }

}  // namespace clogsim
