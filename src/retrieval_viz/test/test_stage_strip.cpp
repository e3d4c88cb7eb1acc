// Which moments of a goal get a picture.
#include <gtest/gtest.h>

#include "retrieval_viz/stage_strip.h"

using retrieval_viz::StripPolicy;

namespace {

std::vector<std::string> pictures(StripPolicy& p, const std::vector<std::string>& stages) {
  std::vector<std::string> out;
  for (const auto& s : stages)
    if (std::string name = p.onFeedback(s); !name.empty()) out.push_back(name);
  return out;
}

}  // namespace

TEST(StripPolicy, AnExecutedRetrievalGivesThePapersFigure3Strip) {
  StripPolicy p;
  const auto names = pictures(p, {"ias",
                                  "ias",
                                  "ias",
                                  "sas",
                                  "sas",
                                  "planning",
                                  "fas",
                                  "fas",
                                  "sas",
                                  "planning",
                                  "done",
                                  "execute: transit",
                                  "execute: transit done",
                                  "execute: step 0 pick",
                                  "execute: step 0 pick done",
                                  "execute: step 0 retreat",
                                  "execute: step 0 retreat done",
                                  "execute: step 1 retreat done",
                                  "execute: target reach",
                                  "execute: target retrieve",
                                  "execute: target retrieve done"});
  const std::vector<std::string> expected = {"initial",   "after_ias",    "after_sas",    "after_fas",
                                             "after_sas", "relocation_1", "relocation_2", "retrieved"};
  EXPECT_EQ(names, expected);
  EXPECT_EQ(p.onResult(true), "");  // already retrieved
}

TEST(StripPolicy, PlanOnlyAndFailedGoalsEndWithTheirOutcome) {
  StripPolicy p;
  EXPECT_EQ(pictures(p, {"dias", "dias", "reachability", "planning", "done"}),
            (std::vector<std::string>{"initial", "after_dias"}));
  EXPECT_EQ(p.onResult(true), "planned");
  p.reset();
  EXPECT_EQ(p.onResult(false), "");  // nothing seen of this goal
  EXPECT_EQ(pictures(p, {"ias", "done"}), (std::vector<std::string>{"initial", "after_ias"}));
  EXPECT_EQ(p.onResult(false), "failed");
}
