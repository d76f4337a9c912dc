// What a regress run tells the CI it runs in, beside JUnit and the report.
// GitHub Actions (GITHUB_ACTIONS=true): one `::error file=…,title=…::message`
// workflow command per failing case on stdout (the runner turns each into an
// annotation on the file), and a Markdown table of the failures and their
// figures appended to the file $GITHUB_STEP_SUMMARY names (the job's summary
// page). GitLab reads the JUnit file (artifacts:reports:junit), nothing here.
#pragma once

#include <string>
#include <vector>

#include "regress/runner.h"

namespace vkphong::regress {

// GitHub's escaping of a workflow command's message: % \r \n as %25 %0D %0A.
std::string github_escape_data(const std::string& s);
// ... and of a property value (file=, title=): also : and , as %3A and %2C.
std::string github_escape_property(const std::string& s);

// The file an annotation is attached to: the scene, or the manifest when the
// scene lies in the assets folder (outside the repository GitHub shows).
std::string annotation_file(const CaseResult& r, const std::string& manifest_path);

// One "::error file=…,title=…::message\n" line per failing case (Error, Missing, Fail).
std::string github_annotations(const std::vector<CaseResult>& results, const std::string& manifest_path);

// "### title", a count line, and a table | case | outcome | figures | of the
// failures (or a line saying there are none), Markdown-safe.
std::string github_step_summary(const std::string& title, const std::vector<CaseResult>& results);

// Under GITHUB_ACTIONS=true: prints the annotations on stdout and appends the
// summary to $GITHUB_STEP_SUMMARY (O_APPEND, never truncated). A missing or
// unwritable summary file is one "vkphong: warning: …" line on stderr, never a
// failed run.
void report_to_ci(const std::string& title, const std::vector<CaseResult>& results, const std::string& manifest_path);

}  // namespace vkphong::regress
