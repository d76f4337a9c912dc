// The JUnit XML report of a regress run (the format CI systems ingest:
// <testsuites><testsuite><testcase> with <failure>, <error> or <skipped>).
#pragma once

#include <string>
#include <vector>

#include "regress/runner.h"

namespace vkphong::regress {

std::string xml_escape(const std::string& s);
// `suite`: the testsuite name (e.g. the manifest's name and the shard).
std::string junit_xml(const std::string& suite, const std::vector<CaseResult>& results, double seconds);

}  // namespace vkphong::regress
