#pragma once
// `valvefsi study STUDY.toml --out OUT --snakefile DIR`: the study as a Snakemake workflow
// (DIR/Snakefile) instead of running it. Its jobs are the study's runs, in the folders the
// built-in driver would use (study_plan.hpp); its last rule is `valvefsi study` itself, which
// finds every run completed and writes the table and the figures. The same file then runs on a
// workstation (`snakemake -j 2`) or a cluster (`snakemake --profile PROFILE`, `--slurm`, ...),
// unchanged, and a workflow stopped half-way resumes as the built-in driver does.

#include "apps/study/study.hpp"

#include <filesystem>

namespace valvefsi::app {

// Writes DIR/Snakefile for the study's runs into OUT; returns the number of runs.
int write_snakefile(const StudyConfig& study, const std::filesystem::path& out, const std::filesystem::path& dir);

}  // namespace valvefsi::app
