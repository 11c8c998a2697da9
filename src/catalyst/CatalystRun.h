#pragma once
// ParaView Catalyst in situ for `clogsim run --catalyst SCRIPT.py` (repeatable).
//
// Every output.catalyst_interval steps the run hands three channels to each
// script (CatalystChannels.h: "fields", "colloids", "deposits"); a script's own
// triggers then decide whether it does anything at that step. The scripts are
// ParaView Python: the paraview.catalyst format of ParaView >= 5.9 (what
// ParaView's File > Save Catalyst State writes) or the older coprocessing one.
//
// This header needs no ParaView: a build without Catalyst (CLOGSIM_CATALYST
// off or not found) compiles CatalystStub.cpp instead, whose checkScripts()
// says so.
#include <memory>
#include <string>
#include <vector>

#include "sim/Config.h"
#include "sim/OutputHook.h"

namespace clogsim::catalyst {

/// Whether this build has ParaView Catalyst.
bool available();

/// Checks the scripts of --catalyst before anything is written: throws
/// ConfigError if this build has no Catalyst or a script is missing, a folder
/// or unreadable. An empty list is fine.
void checkScripts(const std::vector<std::string>& scripts);

/// The output hook that runs `scripts` (checked) every output.catalyst_interval steps.
std::unique_ptr<OutputHook> makeHook(const Config& config, const std::vector<std::string>& scripts);

}  // namespace clogsim::catalyst
