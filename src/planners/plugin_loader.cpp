#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <memory>
#include <stdexcept>

#include "bench_mpi/planners.hpp"
#include "bench_mpi/plugin.hpp"
#include "versioned_planners.hpp"

namespace bench_mpi {
namespace {

constexpr const char* kEntryPoint = "bench_mpi_plugin_planners";
using EntryPoint = decltype(&bench_mpi_plugin_planners);
constexpr const char* kOmplVersionEntryPoint = "bench_mpi_plugin_ompl_version";
using OmplVersionEntryPoint = decltype(&bench_mpi_plugin_ompl_version);

struct LibraryCloser {
    void operator()(void* handle) const { dlclose(handle); }
};
using LibraryHandle = std::unique_ptr<void, LibraryCloser>;

[[noreturn]] void refuse(const std::filesystem::path& library, const std::string& why) {
    throw std::runtime_error("cannot load plugin " + library.string() + ": " + why);
}

// dlerror()'s text without the path it usually starts with: the message names the library.
std::string dlopenFailure(const std::string& opened) {
    const char* error = dlerror();
    std::string text = error ? error : "unknown dlopen error";
    const std::string prefix = opened + ": ";
    if (text.rfind(prefix, 0) == 0) text.erase(0, prefix.size());
    return text;
}

// A name must be writable as a [planner] key, which OMPL.app lower-cases and splits at '.'
// into planner and parameter.
void checkName(const std::filesystem::path& library, const std::string& name) {
    if (name.empty()) refuse(library, "it registers a planner with an empty name");
    if (name.find('.') != std::string::npos) {
        refuse(library, "planner name '" + name +
                            "' holds a '.', which separates a planner from its parameter in "
                            "[planner]");
    }
    if (std::any_of(name.begin(), name.end(), [](unsigned char c) { return std::isupper(c); })) {
        refuse(library, "planner name '" + name +
                            "' has upper-case letters, which [planner] lower-cases; register it "
                            "in lower case");
    }
}

void loadPluginAt(PlannerRegistry& registry, const std::filesystem::path& library,
                  const SourceLocation& where) {
    try {
        loadPlugin(registry, library);
    } catch (const std::runtime_error& e) {
        throw JobError(where, e.what());
    }
}

}  // namespace

void loadPlugin(PlannerRegistry& registry, const std::filesystem::path& library) {
    // dlopen searches the system's library path for a name without '/': a plugin is a file.
    const std::string opened = std::filesystem::absolute(library).string();
    LibraryHandle handle(dlopen(opened.c_str(), RTLD_NOW | RTLD_LOCAL));
    if (!handle) refuse(library, dlopenFailure(opened));

    void* symbol = dlsym(handle.get(), kEntryPoint);
    if (!symbol) {
        refuse(library, std::string("it has no entry point ") + kEntryPoint +
                            "; define it with BENCH_MPI_PLUGIN_PLANNERS from bench_mpi/plugin.hpp");
    }
    std::size_t count = 0;
    int apiVersion = 0;
    const plugin::PlannerFactory* factories =
        reinterpret_cast<EntryPoint>(symbol)(&count, &apiVersion);
    if (apiVersion != plugin::kPluginApiVersion) {
        refuse(library, "it was built for plugin API version " + std::to_string(apiVersion) +
                            ", this bench_mpi reads version " +
                            std::to_string(plugin::kPluginApiVersion) +
                            "; rebuild it against this bench_mpi's bench_mpi/plugin.hpp");
    }

    // libompl's ABI changes with every minor release: a plugin of another series would run
    // its OMPL headers' code against this bench_mpi's libompl.
    void* omplSymbol = dlsym(handle.get(), kOmplVersionEntryPoint);
    if (!omplSymbol) {
        refuse(library, std::string("it has no entry point ") + kOmplVersionEntryPoint +
                            "; define its planners with BENCH_MPI_PLUGIN_PLANNERS from "
                            "bench_mpi/plugin.hpp");
    }
    const int omplVersion = reinterpret_cast<OmplVersionEntryPoint>(omplSymbol)();
    if (omplVersion / 1000 != OMPL_VERSION_VALUE / 1000) {
        refuse(library, "it was built against " + planners::omplRelease(omplVersion) +
                            ", this bench_mpi against " +
                            planners::omplRelease(OMPL_VERSION_VALUE) +
                            "; rebuild it against the same OMPL (its CMake package and "
                            "bench_mpi.pc name it)");
    }

    // Added to a copy, so that a bad entry leaves `registry` as it was.
    PlannerRegistry extended = registry;
    for (std::size_t i = 0; i < count; ++i) {
        const plugin::PlannerFactory& factory = factories[i];
        const std::string name = factory.shortName ? factory.shortName : "";
        checkName(library, name);
        if (extended.find(name, PlannerKind::Geometric))
            refuse(library, "planner name '" + name + "' is already registered");
        if (!factory.allocate) refuse(library, "planner '" + name + "' has no allocate function");
        extended.add({name, factory.className ? factory.className : name, factory.allocate,
                      PlannerKind::Geometric, "plugin " + library.filename().string()});
    }
    registry = std::move(extended);
    // The planners' code lives in the library, so it is never closed: it stays loaded for the
    // life of the process (and of any forked run).
    handle.release();
}

PlannerRegistry plannerRegistryFor(const Job& job,
                                   const std::vector<std::filesystem::path>& extraPlugins) {
    PlannerRegistry registry = PlannerRegistry::builtin();
    for (const PluginFile& plugin : job.plugins) loadPluginAt(registry, plugin.path, plugin.where);
    // The loader's message names the library, so the location need only say where it came from.
    for (const std::filesystem::path& library : extraPlugins)
        loadPluginAt(registry, library, SourceLocation{"--plugin", 0});
    return registry;
}

}  // namespace bench_mpi
