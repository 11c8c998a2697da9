// clogsim darcy RUN...: the Darcy curve of run folders at different pressure
// gradients (study/Darcy.h): a table, the log-log slope, optionally a CSV.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <sstream>

#include "app/Command.h"
#include "core/Files.h"
#include "study/Darcy.h"
#include "core/Format.h"

namespace clogsim {
namespace {

int darcy(const std::vector<std::string>& runs, const std::string& output) {
  std::vector<study::DarcyPoint> pts;
  for (const std::string& dir : runs) pts.push_back(study::darcyPoint(dir));
  const study::DarcyFit f = study::fitDarcy(pts);
  std::ostringstream os;
  os << provenanceComment() << "# Darcy curve: steady flux against pressure gradient (mean after run.warmup)\n"
     << "# run: index of the run folder listed below; gradient: dP/dy = rho g, kT/a0^3; flux, flux_error: a0^2/t0; "
        "k = flux / gradient\n"
     << "# log-log slope " << significant(f.slope, 5) << " +- " << significant(f.slopeError, 2) << " (weighted least squares, chi2/dof "
     << significant(f.chi2PerDof, 3) << ")\n";
  for (std::size_t i = 0; i < pts.size(); ++i) os << "# run " << i << ": " << pts[i].run << "\n";
  os << "run,gradient,flux,flux_error,k\n";
  std::printf("%-40s %12s %12s %10s %12s\n", "run", "dP/dy", "flux", "error", "flux/(dP/dy)");
  std::printf("%-40s %12s %12s %10s %12s\n", "", "kT/a0^3", "a0^2/t0", "a0^2/t0", "a0^5/(kT t0)");
  for (const study::DarcyPoint& p : pts) {
    std::printf("%-40s %12.5g %12.5g %10.2g %12.5g\n", p.run.c_str(), p.gradient, p.flux, p.error,
                p.flux / p.gradient);
    os << (&p - pts.data()) << "," << p.gradient << "," << p.flux << "," << p.error << "," << p.flux / p.gradient << "\n";
  }
  std::printf("log-log slope: %.4f +- %.4f (Darcy: 1; chi2/dof %.3g; flux errors from blocks of 2 tau)\n", f.slope, f.slopeError, f.chi2PerDof);
  if (!output.empty()) {
    writeFileAtomic(output, os.str());
    std::printf("wrote %s\n", output.c_str());
  }
  return 0;
}

class DarcyCommand : public Command {
 public:
  explicit DarcyCommand(CLI::App& app) {
    cmd_ = app.add_subcommand("darcy", "steady flux against pressure gradient of run folders, log-log slope");
    cmd_->add_option("runs", runs_, "run folders at different gradients")->required();
    cmd_->add_option("-o,--output", output_, "CSV to write (run, gradient, flux, error, k)");
  }
  bool chosen() const override { return cmd_->parsed(); }
  int run() override { return darcy(runs_, output_); }

 private:
  CLI::App* cmd_;
  std::vector<std::string> runs_;
  std::string output_;
};

}  // namespace

std::unique_ptr<Command> makeDarcyCommand(CLI::App& app) { return std::make_unique<DarcyCommand>(app); }

}  // namespace clogsim
