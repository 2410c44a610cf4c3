#pragma once
// Reading the files a robot problem names, and where their errors are reported. Internal to the
// robot module.

#include <string>

#include <tinyxml2.h>

#include "bench_mpi/config.hpp"

namespace bench_mpi::robot {

// The whole file; a JobError at the cfg line that names it when it cannot be read.
std::string readFileText(const JobFile& file, const std::string& what);

// A line of a file a job names: "scene0001.yaml:12" (the path as the cfg writes it, so that a
// message reads as the job does).
SourceLocation lineOf(const JobFile& file, int line);

// An XML file parsed by tinyxml2; malformed XML is a JobError at its line.
void parseXml(const JobFile& file, const std::string& text, tinyxml2::XMLDocument& document);

// An attribute's text; a JobError at the element's line when it is missing.
std::string requiredAttribute(const JobFile& file, const tinyxml2::XMLElement& element,
                              const char* name);

}  // namespace bench_mpi::robot
