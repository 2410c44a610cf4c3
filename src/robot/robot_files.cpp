#include "robot_files.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace bench_mpi::robot {

std::string readFileText(const JobFile& file, const std::string& what) {
    const auto fail = [&](const std::string& why) {
        return JobError(file.where, "cannot read the " + what + " '" + file.asWritten +
                                        "' (resolved to " + file.path.string() + "): " + why);
    };
    std::error_code error;
    if (std::filesystem::is_directory(file.path, error)) throw fail("it is a folder");
    std::ifstream in(file.path, std::ios::binary);
    if (!in) throw fail(std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw fail(std::strerror(errno));
    return text.str();
}

SourceLocation lineOf(const JobFile& file, int line) { return {file.asWritten, line}; }

void parseXml(const JobFile& file, const std::string& text, tinyxml2::XMLDocument& document) {
    if (document.Parse(text.data(), text.size()) == tinyxml2::XML_SUCCESS) return;
    const char* why = document.ErrorStr();
    throw JobError(lineOf(file, document.ErrorLineNum()),
                   std::string("malformed XML: ") + (why ? why : "tinyxml2 cannot read it"));
}

std::string requiredAttribute(const JobFile& file, const tinyxml2::XMLElement& element,
                              const char* name) {
    const char* value = element.Attribute(name);
    if (!value)
        throw JobError(lineOf(file, element.GetLineNum()),
                       std::string("<") + element.Name() + "> has no " + name + " attribute");
    return value;
}

}  // namespace bench_mpi::robot
