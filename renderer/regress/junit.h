// The JUnit XML report of a regress run (the format CI systems ingest:
// <testsuites><testsuite><testcase> with <failure>, <error> or <skipped>).
#pragma once

#include <string>
#include <vector>

#include "regress/runner.h"

namespace vkphong::regress {

// Escaped for XML text and attributes; what XML 1.0 cannot hold (control
// characters, U+FFFE, U+FFFF) becomes '?', a byte that is not UTF-8 "\xHH".
std::string xml_escape(const std::string& s);
struct JunitSuite {
  std::string name;
  const std::vector<CaseResult>* results;
  double seconds;
};
// One <testsuite> per suite, the totals summed (time: the longest suite's).
std::string junit_xml(const std::vector<JunitSuite>& suites);
// `suite`: the testsuite name (e.g. the manifest's name and the shard).
std::string junit_xml(const std::string& suite, const std::vector<CaseResult>& results, double seconds);

}  // namespace vkphong::regress
