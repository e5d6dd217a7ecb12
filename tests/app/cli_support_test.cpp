// Command-line validators with readable bounds, and "did you mean" for mistyped options
// and subcommands, on a CLI11 app shaped like prisme's.
#include "app/cli_support.h"

#include <gtest/gtest.h>

namespace prisme::app {
namespace {

// Parses `args` (without the program name) and returns the error message, "" on success.
std::string parseError(CLI::App& app, std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());  // CLI11 takes them last-first
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return {};
}

struct FakePrisme {
  CLI::App app{"prisme"};
  int spp = 1;
  uint64_t seed = 0;
  double white = 1.0;
  std::string scene;
  FakePrisme() {
    app.require_subcommand(1);
    CLI::App* render = app.add_subcommand("render", "render a scene");
    render->add_option("scene", scene)->required();
    render->add_option("--spp", spp)->check(intRange(1, 1 << 24));
    render->add_option("--seed", seed)->check(seedRange());
    render->add_flag("--spectral");
    render->add_option("-o,--output", scene);
    CLI::App* diff = app.add_subcommand("diff", "compare two images");
    diff->add_option("--white", white)->check(positiveNumber());
    app.add_subcommand("montage", "images in a grid");
  }
};

TEST(CliSupport, IntRangeNamesReadableBounds) {
  FakePrisme p;
  std::string message = parseError(p.app, {"render", "s.json", "--spp", "0"});
  EXPECT_NE(message.find("0 is out of range"), std::string::npos) << message;
  EXPECT_NE(message.find("from 1 to 16777216"), std::string::npos) << message;
  EXPECT_LT(message.size(), 120u) << message;
}

TEST(CliSupport, IntRangeRejectsFractionsAndOverflow) {
  FakePrisme p;
  EXPECT_NE(parseError(p.app, {"render", "s.json", "--spp", "2.5"}).find("not a whole number"),
            std::string::npos);
  FakePrisme q;
  EXPECT_NE(
      parseError(q.app, {"render", "s.json", "--spp", "99999999999999999999"}).find("out of range"),
      std::string::npos);
  FakePrisme r;
  EXPECT_EQ(parseError(r.app, {"render", "s.json", "--spp", "16777216"}), "");
  EXPECT_EQ(r.spp, 16777216);
}

TEST(CliSupport, PositiveNumberHasNoThreeHundredDigitBound) {
  FakePrisme p;
  std::string message = parseError(p.app, {"diff", "--white", "0"});
  EXPECT_NE(message.find("expected a number greater than 0"), std::string::npos) << message;
  EXPECT_EQ(message.find("179769"), std::string::npos) << message;
  FakePrisme q;
  EXPECT_EQ(parseError(q.app, {"diff", "--white", "1e-3"}), "");
}

// The scene file's bounds: a negative seed does not wrap to 2^64 - 1, and 2^53 is the largest.
TEST(CliSupport, SeedRangeRefusesNegativeAndBeyondTwoToThe53) {
  for (const char* bad : {"-1", "9007199254740993", "1.5", "", "+3"}) {
    FakePrisme p;
    std::string message = parseError(p.app, {"render", "s.json", "--seed", bad});
    EXPECT_NE(message.find("2^53"), std::string::npos) << bad << ": " << message;
  }
  FakePrisme q;
  EXPECT_EQ(parseError(q.app, {"render", "s.json", "--seed", "9007199254740992"}), "");
  EXPECT_EQ(q.seed, 9007199254740992ull);
}

TEST(CliSupport, MistypedOptionSuggestsTheClosestOfItsCommand) {
  FakePrisme p;
  EXPECT_NE(parseError(p.app, {"render", "s.json", "--sp", "4"}), "");
  std::string message = unknownArgumentMessage(p.app);
  EXPECT_NE(message.find("unknown option '--sp' for 'prisme render'"), std::string::npos)
      << message;
  EXPECT_NE(message.find("did you mean '--spp'?"), std::string::npos) << message;
}

TEST(CliSupport, MistypedOptionWithValueIsNamedWithoutTheValue) {
  FakePrisme p;
  EXPECT_NE(parseError(p.app, {"render", "s.json", "--spectrl=1"}), "");
  std::string message = unknownArgumentMessage(p.app);
  EXPECT_NE(message.find("unknown option '--spectrl'"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean '--spectral'?"), std::string::npos) << message;
}

TEST(CliSupport, MistypedOptionBeforeThePositionalIsStillNamed) {
  // "--sp" is unknown, so "4" becomes the scene and "s.json" an extra argument.
  FakePrisme p;
  EXPECT_NE(parseError(p.app, {"render", "--sp", "4", "s.json"}), "");
  EXPECT_NE(unknownArgumentMessage(p.app).find("did you mean '--spp'?"), std::string::npos);
}

TEST(CliSupport, MistypedSubcommandSuggestsTheClosestCommand) {
  FakePrisme p;
  EXPECT_NE(parseError(p.app, {"rendr", "s.json"}), "");
  std::string message = unknownArgumentMessage(p.app);
  EXPECT_NE(message.find("unknown command 'rendr'; did you mean 'render'?"), std::string::npos)
      << message;
}

TEST(CliSupport, FarOffNamesPointAtHelpInsteadOfAGuess) {
  FakePrisme p;
  EXPECT_NE(parseError(p.app, {"render", "s.json", "--working-space-of-doom"}), "");
  std::string message = unknownArgumentMessage(p.app);
  EXPECT_EQ(message.find("did you mean"), std::string::npos) << message;
  EXPECT_NE(message.find("'prisme render --help' lists the options"), std::string::npos) << message;
  FakePrisme q;
  EXPECT_NE(parseError(q.app, {"photograph"}), "");
  EXPECT_NE(unknownArgumentMessage(q.app).find("'prisme --help' lists the commands"),
            std::string::npos);
}

TEST(CliSupport, NoMessageWhenEveryArgumentWasKnown) {
  FakePrisme p;
  EXPECT_NE(parseError(p.app, {"render", "--spp", "0", "s.json"}), "");  // a range error
  EXPECT_EQ(unknownArgumentMessage(p.app), "");
}

}  // namespace
}  // namespace prisme::app
