#pragma once
// A campaign's output folder and its tables. The folder holds campaign.json (the manifest: rows,
// paper numbers, every job with its `loong sim` arguments), trials/<job>.json (one `loong sim
// --trial-index` result per trial, written atomically) and, after a merge, the tables and charts.
//
// What "byte for byte" covers: tables.md, success.svg, speed.svg and top_<row>.svg are built
// only from the flights' deterministic outcomes (success, flight time, speeds, the flown track)
// in job order, so they are identical however the trials were distributed (one process, local
// workers, GNU parallel, Slurm). Compute time per cycle is thread CPU time and differs run to
// run: it goes to timings.md, which is never compared.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "campaign/campaign_file.hpp"

namespace loong::campaign {

// The manifest of `jobs` (deterministic for equal campaign, jobs and output folder).
nlohmann::json manifest_json(const Campaign& campaign, const std::vector<Job>& jobs);

// Writes <out>/campaign.json; throws CampaignError when the folder already holds a different
// manifest (results of another campaign or of an edited file: use a fresh folder).
void write_manifest(const std::filesystem::path& out, const nlohmann::json& manifest);
nlohmann::json read_manifest(const std::filesystem::path& out);

// A trial's result file is complete: it parses and holds the one trial of `trial_index`.
// (Results are written through a temporary file and a rename, so a killed job leaves none.)
bool result_complete(const std::filesystem::path& file, int trial_index);

struct MergeSummary {
  int jobs = 0, results = 0;          // expected, present
  std::string tables_md, timings_md;  // also written to the folder
  std::vector<std::string> written;   // file names, in the folder
};

// Builds tables.md, timings.md, success.svg, speed.svg and per row top_<row id>.svg from the
// results present (a row with missing trials says so in its table line).
MergeSummary merge_results(const std::filesystem::path& out);

}  // namespace loong::campaign
