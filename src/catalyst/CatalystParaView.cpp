// The ParaView side of Catalyst (CatalystBackend.h), built as the module
// libclogsim_catalyst_paraview.so that the program loads for --catalyst.
//
// Each script gets its own vtkCPProcessor and data description, so a failure
// is known to be that script's, and a script's own triggers (extractor and
// global frequencies, Live) decide per call whether it does anything; the
// channels it needs are built once per call and shared between scripts.
// The processors run with the run folder as working directory: relative
// extract folders of a script (options.ExtractsOutputDirectory) land in it.
#include <vtkCPDataDescription.h>
#include <vtkCPInputDataDescription.h>
#include <vtkCPProcessor.h>
#include <vtkCPPythonPipeline.h>
#include <vtkCPPythonScriptPipeline.h>
#include <vtkCPPythonScriptV2Pipeline.h>
#include <vtkDataObject.h>
#include <vtkPythonInterpreter.h>
#include <vtkSmartPointer.h>
#ifdef CLOGSIM_CATALYST_MPI
#include <mpi.h>
#include <vtkMPI.h>
#endif

#include <chrono>
#include <exception>
#include <map>
#include <sstream>

#include "catalyst/CatalystBackend.h"
#include "catalyst/CatalystGrids.h"
#include "catalyst/CatalystMessages.h"

namespace clogsim::catalyst {
namespace {
// Starts a Catalyst processor. Under mpirun only rank 0 runs the outputs (on
// the state gathered for them), so Catalyst gets MPI_COMM_SELF: with the
// default, MPI_COMM_WORLD, ParaView would wait for ranks that never come.
bool initialize(vtkCPProcessor& processor, const std::string& runDir) {
#ifdef CLOGSIM_CATALYST_MPI
  int mpiStarted = 0;
  MPI_Initialized(&mpiStarted);
  if (mpiStarted) {
    static MPI_Comm self = MPI_COMM_SELF;
    vtkMPICommunicatorOpaqueComm comm(&self);
    return processor.Initialize(comm, runDir.c_str()) != 0;
  }
#endif
  return processor.Initialize(runDir.c_str()) != 0;
}

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A Python string literal of `s`.
std::string pyString(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\\' || c == '\'') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "'";
}

// Run once in ParaView's interpreter before any script is imported. It adapts
// paraview.catalyst (ParaView 5.11) to what clogsim promises its users:
//  * a script that asks for a channel this run does not have (a producer
//    registered under another name) fails at that line, instead of getting
//    an empty source;
//  * a reader registered as "fields.pvd" (the name ParaView gives the run's
//    series when opened in the GUI, hence in a saved Catalyst state) is the
//    "fields" channel; the same for colloids and deposits;
//  * only the channels a script created producers for are built for it
//    (ParaView would otherwise ask for every channel at every call);
//  * creating a view without an X server fails with what to do, where
//    ParaView's X-only render window would abort the process.
// Each patch is skipped if ParaView's internals differ from 5.11's.
constexpr const char* kSetupPython = R"PY(
def _clogsim_catalyst_setup(channels, aliases, note):
    import os
    from paraview import simple
    from paraview import catalyst
    from paraview.catalyst import detail, v2_internals

    try:
        original_name = detail._transform_registration_name
        def transform(name):
            name = original_name(name)
            return aliases.get(name, name)
        detail._transform_registration_name = transform
    except AttributeError:
        pass

    used = {}
    try:
        original_create = detail.CreateProducer
        def create_producer(name):
            producer = original_create(name)
            used.setdefault(catalyst.get_script_filename(), set()).add(detail._transform_registration_name(name))
            return producer
        detail.CreateProducer = create_producer

        original_request = v2_internals.do_request_data_description
        def request(module, description):
            if original_request(module, description):
                return True
            mine = used.get(catalyst.get_script_filename())
            if not mine:
                return False
            for i in range(description.GetNumberOfInputDescriptions()):
                if description.GetInputDescriptionName(i) in mine:
                    description.GetInputDescription(i).AllFieldsOn()
                    description.GetInputDescription(i).GenerateMeshOn()
            return True
        v2_internals.do_request_data_description = request
    except AttributeError:
        pass

    def checked_producer(make):
        def producer(*args, **kwargs):
            name = kwargs.get('registrationName', kwargs.get('guiName'))
            if detail.IsInsitu() and not detail.IsInsituInput(name):
                raise LookupError("no Catalyst channel named %r: %s" % (name, note))
            return make(*args, **kwargs)
        producer.__doc__ = make.__doc__
        return producer
    for kind in ('TrivialProducer', 'PVTrivialProducer'):
        if hasattr(simple, kind):
            setattr(simple, kind, checked_producer(getattr(simple, kind)))

    x_server = {}  # 'ok', and 'handle': the connection kept open
    def require_x():
        if not x_server:
            x_server['ok'] = False
            display = os.environ.get('DISPLAY', '')
            if display:
                import ctypes, ctypes.util
                try:
                    x11 = ctypes.CDLL(ctypes.util.find_library('X11') or 'libX11.so.6')
                    x11.XOpenDisplay.restype = ctypes.c_void_p
                    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
                    # Never closed: when its only client leaves, Xvfb resets
                    # itself, and ParaView's own connection a moment later
                    # then fails ("bad X server connection").
                    x_server['handle'] = x11.XOpenDisplay(display.encode())
                    x_server['ok'] = bool(x_server['handle'])
                except OSError:
                    pass
        if not x_server['ok']:
            raise RuntimeError(
                "rendering in situ needs an X server (DISPLAY=%r): ParaView's Debian build draws through X "
                "only; run clogsim under xvfb-run -a -s '-screen 0 1920x1080x24 +extension GLX' "
                "(clogsim render and output.frame_interval draw without X)" % os.environ.get('DISPLAY', ''))
    create_view = simple.CreateView
    def checked_view(*args, **kwargs):
        require_x()
        return create_view(*args, **kwargs)
    checked_view.__doc__ = create_view.__doc__
    simple.CreateView = checked_view

def _clogsim_check_syntax(path):
    import os
    if os.path.isfile(path):
        with open(path, 'rb') as source:
            compile(source.read(), path, 'exec')
)PY";

class ParaViewBackend : public Backend {
 public:
  ~ParaViewBackend() override;
  std::string start(const BackendStart& start) override;
  std::string call(double time, std::uint64_t step, ChannelSource& source) override;
  void finish(const std::string& costs) override;

 private:
  struct Script {
    ScriptName name;
    vtkSmartPointer<vtkCPProcessor> processor;
    vtkSmartPointer<vtkCPDataDescription> description;
    bool called = false;  ///< CoProcess has run once (the script is imported then)
    std::int64_t calls = 0;
    double seconds = 0.0;
  };
  /// The one-line message of a failure of `script`: from Python's traceback
  /// if there is one, else `fallback`; `when` e.g. "at step 100".
  std::string failure(const Script& script, const std::string& when, const std::string& fallback) const;
  vtkDataObject* grid(const std::string& name, ChannelSource& source);

  std::vector<Script> scripts_;
  MessageLog log_;
  std::map<std::string, vtkSmartPointer<vtkDataObject>> grids_, previousGrids_;
  bool finished_ = false;
};

ParaViewBackend::~ParaViewBackend() {
  if (!finished_) finish("");
}

std::string ParaViewBackend::failure(const Script& sc, const std::string& when, const std::string& fallback) const {
  const std::string& text = log_.recent();
  const bool python = hasPythonError(text);
  std::string what = python || fallback.empty() ? describeFailure(text, sc.name.absolute, sc.name.shown)
                                                : "catalyst script '" + sc.name.shown + "': " + fallback;
  if (!when.empty()) what += " (" + when + ")";
  return what + (python ? "; the Python traceback is in " : "; ParaView's messages are in ") + log_.path();
}

std::string ParaViewBackend::start(const BackendStart& st) {
  const auto t0 = Clock::now();
  try {
    log_.open(st.logPath);
  } catch (const std::exception& e) {
    return e.what();
  }
  for (const ScriptName& n : st.scripts) {
    scripts_.emplace_back();
    scripts_.back().name = n;
  }
  {
    // Starting ParaView installs its own output window: the scope below comes after.
    MessageScope starting(log_);
    for (Script& sc : scripts_) {
      log_.clear();
      sc.processor = vtkSmartPointer<vtkCPProcessor>::New();
      if (!initialize(*sc.processor, st.runDir)) return failure(sc, "", "ParaView Catalyst did not start");
    }
  }
  const double paraviewSeconds = since(t0);
  MessageScope scope(log_);
  bool pythonReady = false;
  for (Script& sc : scripts_) {
    log_.clear();
    // A script without a version marker is taken as paraview.catalyst
    // (version 2), the format ParaView 5.9 and later save.
    vtkSmartPointer<vtkCPPythonPipeline> pipeline = vtkCPPythonPipeline::CreatePipeline(sc.name.absolute.c_str(), 2);
    if (!pipeline) return failure(sc, "", "not a Catalyst script ParaView can load");
    if (!pythonReady) {  // the pipeline's construction started Python
      std::string aliases, names;
      for (const std::string& n : st.channels) {
        aliases += pyString(n + ".pvd") + ": " + pyString(n) + ", ";
        names += pyString(n) + ", ";
      }
      const std::string setup = std::string(kSetupPython) + "\n_clogsim_catalyst_setup([" + names + "], {" + aliases +
                                "}, " + pyString(st.channelNote) + ")\n";
      if (vtkPythonInterpreter::RunSimpleString(setup.c_str()) != 0)
        return "clogsim's Catalyst set-up failed in ParaView's Python; see " + log_.path();
      pythonReady = true;
    }
    // Syntax errors now, before the first step, rather than at the first import.
    const std::string check = "_clogsim_check_syntax(" + pyString(sc.name.absolute) + ")";
    if (vtkPythonInterpreter::RunSimpleString(check.c_str()) != 0) return failure(sc, "", "");
    bool loaded = false;
    if (auto* v2 = vtkCPPythonScriptV2Pipeline::SafeDownCast(pipeline))
      loaded = v2->Initialize(sc.name.absolute.c_str());
    else if (auto* v1 = vtkCPPythonScriptPipeline::SafeDownCast(pipeline))
      loaded = v1->Initialize(sc.name.absolute.c_str()) != 0;
    if (!loaded || hasPythonError(log_.recent())) return failure(sc, "", "");
    sc.processor->AddPipeline(pipeline);
    sc.description = vtkSmartPointer<vtkCPDataDescription>::New();
    for (const std::string& n : st.channels) sc.description->AddInput(n.c_str());
  }
  std::ostringstream os;
  os << "# clogsim: ParaView started in " << paraviewSeconds << " s, Python and the scripts loaded in "
     << since(t0) - paraviewSeconds << " s\n";
  log_.write(os.str());
  log_.clear();
  return "";
}

vtkDataObject* ParaViewBackend::grid(const std::string& name, ChannelSource& source) {
  auto it = grids_.find(name);
  if (it == grids_.end()) it = grids_.emplace(name, makeGrid(source.channel(name))).first;
  return it->second;
}

std::string ParaViewBackend::call(double time, std::uint64_t step, ChannelSource& source) {
  // Pipelines may hold last call's grids until they are handed new ones.
  previousGrids_ = std::move(grids_);
  grids_.clear();
  MessageScope scope(log_);
  const std::string when = "at step " + std::to_string(step);
  for (Script& sc : scripts_) {
    const auto t0 = Clock::now();
    vtkCPDataDescription* dd = sc.description;
    dd->SetTimeData(time, static_cast<vtkIdType>(step));
    log_.clear();
    try {
      const bool wanted = sc.processor->RequestDataDescription(dd) != 0;
      if (hasPythonError(log_.recent())) return failure(sc, when, "");
      if (!wanted) continue;
      for (unsigned i = 0; i < dd->GetNumberOfInputDescriptions(); ++i) {
        vtkCPInputDataDescription* in = dd->GetInputDescription(i);
        const std::string name = dd->GetInputDescriptionName(i);
        // A script's first call imports it, and it may create a producer for
        // any channel then: all are handed over once.
        if (!sc.called || in->GetIfGridIsNecessary()) {
          vtkDataObject* g = grid(name, source);
          in->SetGrid(g);
          const ChannelView& v = source.channel(name);
          in->SetWholeExtent(const_cast<int*>(v.wholeExtent));
        }
      }
      const bool ok = sc.processor->CoProcess(dd) != 0;
      sc.called = true;
      if (!ok || hasPythonError(log_.recent())) return failure(sc, when, "");
    } catch (const std::exception& e) {
      return "catalyst script '" + sc.name.shown + "' " + when + ": " + e.what();
    }
    ++sc.calls;
    sc.seconds += since(t0);
  }
  return "";
}

void ParaViewBackend::finish(const std::string& costs) {
  if (finished_) return;
  finished_ = true;
  {
    MessageScope scope(log_);
    for (Script& sc : scripts_)
      if (sc.processor) sc.processor->Finalize();
  }
  std::ostringstream os;
  os << costs;
  for (const Script& sc : scripts_)
    os << "#   " << sc.name.shown << ": " << sc.calls << " calls with data, " << sc.seconds << " s\n";
  log_.write(os.str());
  grids_.clear();
  previousGrids_.clear();
  scripts_.clear();  // the processors go before ParaView's own finalisation at exit
}

}  // namespace
}  // namespace clogsim::catalyst

extern "C" clogsim::catalyst::Backend* clogsim_catalyst_backend(int abi) {
  if (abi != clogsim::catalyst::kBackendAbi) return nullptr;
  return new clogsim::catalyst::ParaViewBackend();
}
