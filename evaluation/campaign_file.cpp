#include "evaluation/campaign_file.hpp"

#include <fmt/format.h>

#include "support/diagnostic.hpp"
#include "support/source.hpp"

namespace sc::evaluation {

std::string campaign_text(const CampaignDescription& campaign) {
  std::string out = "campaign\t1\n";
  for (const auto& p : campaign.pipelines) out += fmt::format("pipeline\t{}\n", p);
  for (const auto& [key, value] : campaign.settings) out += fmt::format("setting\t{}\t{}\n", key, value);
  for (const auto& p : campaign.problems) out += fmt::format("problem\t{}\n", p);
  return out;
}

CampaignDescription read_campaign(uint32_t file) {
  const SourceManager& sources = SourceManager::global();
  std::string_view text = sources.file(file).text;
  CampaignDescription campaign;
  size_t offset = 0;
  bool header = false;
  while (offset < text.size()) {
    size_t end = text.find('\n', offset);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(offset, end - offset);
    SourceLoc loc = sources.locate(file, offset);
    offset = end + 1;
    if (line.empty()) continue;
    size_t tab = line.find('\t');
    std::string_view kind = line.substr(0, tab);
    std::string_view rest = tab == std::string_view::npos ? std::string_view() : line.substr(tab + 1);
    if (!header) {
      if (kind != "campaign" || rest != "1") throw Error("expected 'campaign<TAB>1' (a shopchimp campaign folder)", loc);
      header = true;
    } else if (kind == "pipeline" && !rest.empty()) {
      campaign.pipelines.emplace_back(rest);
    } else if (kind == "problem" && !rest.empty()) {
      campaign.problems.emplace_back(rest);
    } else if (kind == "setting" && rest.find('\t') != std::string_view::npos) {
      size_t split = rest.find('\t');
      campaign.settings.emplace_back(std::string(rest.substr(0, split)), std::string(rest.substr(split + 1)));
    } else {
      throw Error(fmt::format("expected a pipeline, setting or problem line but found '{}'", line), loc);
    }
  }
  if (!header) throw Error("expected 'campaign<TAB>1' but the file is empty", sources.locate(file, 0));
  return campaign;
}

CampaignDescription load_campaign(const std::string& path) { return read_campaign(SourceManager::global().load(path)); }

}  // namespace sc::evaluation
