#pragma once
// campaign.tsv: what a campaign is, written by the first run into its output folder.
//   campaign <TAB> 1
//   pipeline <TAB> NAME            (report order)
//   setting <TAB> KEY <TAB> VALUE  (model, limits, ...: shown in the report)
//   problem <TAB> NAME             (campaign order, all shards)
// Runs that resume, and shards that are merged, must have the same file byte for byte.
#include <string>
#include <utility>
#include <vector>

namespace sc::evaluation {

struct CampaignDescription {
  std::vector<std::string> pipelines;
  std::vector<std::pair<std::string, std::string>> settings;
  std::vector<std::string> problems;
};

std::string campaign_text(const CampaignDescription& campaign);
// Reads a file registered in SourceManager::global(); sc::Error at a malformed line.
CampaignDescription read_campaign(uint32_t file);
CampaignDescription load_campaign(const std::string& path);

}  // namespace sc::evaluation
