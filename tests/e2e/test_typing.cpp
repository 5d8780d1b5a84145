// test_typing.cpp - end-to-end promises on the seated typing scene, clean and with single hard cases.
#include "e2e.h"

using hot::e2e::runOnce;

// Every promise of the work item that applies to typing holds: head found
// in >= 98 % of the frames where it is visible, head within 2 cm and hands
// within 4 cm median of their truth centroids, no left/right swap longer
// than 500 ms, arm angles within 5 degrees median, and the priority
// threshold of table 4.6 for agitation without motion (medium). The bounds
// are the promises themselves. The variants are those under which all of
// them hold today (hot_eval's table, docs/BENCHMARKS.md, has the others):
// skinFurniture since the head's extent is its own connected skin and a
// hand tracked onto the cabinet's alias is dropped, lightingChanges since
// the hand size rule refuses the desk's slice in front of the face, hard
// since a located hand is its arm's end, not the bare forearm found behind
// it (handLocateArmEnd: left hand 18.1 -> 3.5 cm median).
class TypingE2E : public testing::TestWithParam<std::string> {};

TEST_P(TypingE2E, AllPromisesHold)
{
    hot::e2e::expectAllHold(runOnce("typing", GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Variants, TypingE2E,
                         testing::Values("clean", "beigeShirt", "jpeg", "noise", "motionBlur", "secondPerson",
                                         "weakTexture", "realLens", "tilt", "bareForearms", "skinFurniture",
                                         "lightingChanges", "hard"),
                         hot::e2e::variantName);

namespace {
// typing lightingChanges at scene seed `seed` (textures, noise, jitter),
// with the module's settings changed by `change` from the defaults.
hot::eval::Metrics lightingAtSeed(std::uint64_t seed, const std::function<void(hlModuleParams &)> &change)
{
    hot::scene::SceneOptions scene;
    scene.scenario = "typing";
    EXPECT_TRUE(hot::eval::applyVariant("lightingChanges", scene));
    scene.seed = seed;
    hot::eval::EvalOptions options;
    change(options.config.module);
    hot::eval::Metrics metrics = hot::eval::evaluate(scene, options);
    EXPECT_TRUE(metrics.error.empty()) << metrics.error;
    std::printf("typing/lightingChanges seed %llu: right %.2f cm, left %.2f cm, swap %.0f ms\n",
                static_cast<unsigned long long>(seed), metrics.rightHand.medianErrorCm,
                metrics.leftHand.medianErrorCm, metrics.swaps.longestMs);
    return metrics;
}
} // namespace

// Under the lighting drift the grey desk (nr = ng = 83.3) is carried into
// the fixed skin box's nr range while the light is warm, and at seed 2 the
// right hand was located on the desk 30-39 cm beside it and kept there for
// frames 0-56. With the hands' box following the face's nr
// (handSkinFromFace, docs/CHANGES.md "What changed" 58, 89 and 91) every
// promise holds. Asserted at seed 2: all hold with the
// option, the right hand more than 10 cm off without it and without the
// face's colour rule (handFaceColourMinPct, below; 35 cm measured).
TEST(TypingE2E, HandSkinFromFaceKeepsTheDeskOutAtSeed2)
{
    const hot::eval::Metrics with = lightingAtSeed(2, [](hlModuleParams &m) {
        m.handSkinFromFace = true;
        m.handFaceColourMinPct = 0.0;
    });
    const hot::eval::Metrics without = lightingAtSeed(2, [](hlModuleParams &m) {
        m.handSkinFromFace = false;
        m.handFaceColourMinPct = 0.0;
    });
    hot::e2e::expectAllHold(with);
    EXPECT_GT(without.rightHand.medianErrorCm, 10.0);
}

// The box stays fixed, and a hand candidate needs a core of the face's own
// skin colour (handFaceColourMinPct of a hand's area within
// handFaceColourRadius of the face's mean chromaticity, docs/CHANGES.md
// "What changed" 66): the desk pieces the warm light carried into the box
// hold none (14-16 units off the face) and are refused, located or
// tracked. At seed 3 both hands were located on the desk and tracked onto
// each other's places (42.5 / 31.1 cm, swap 2267 ms). Asserted with the box
// fixed (handSkinFromFace off, as when the rule was made): every promise
// with the rule, both hands over 10 cm off and a swap over 500 ms without.
TEST(TypingE2E, FaceColourKeepsTheDeskOutAtSeed3)
{
    const hot::eval::Metrics with = lightingAtSeed(3, [](hlModuleParams &m) { m.handSkinFromFace = false; });
    const hot::eval::Metrics without = lightingAtSeed(3, [](hlModuleParams &m) {
        m.handSkinFromFace = false;
        m.handFaceColourMinPct = 0.0;
    });
    hot::e2e::expectAllHold(with);
    EXPECT_GT(without.rightHand.medianErrorCm, 10.0);
    EXPECT_GT(without.leftHand.medianErrorCm, 10.0);
    EXPECT_GT(without.swaps.longestMs, 500.0);
}

// In the hard room the warm light carries the grey desk (nr 84-92, ng
// 81-88 beside the hands) to the fixed box's lower corner (nr 85, ng 83),
// its noise half inside it: the speckled desk joined the typing hands'
// skin. At seed 7 (hot_eval --seed 7 --scenarios typing --variants hard
// --trace) the right hand was refused as furniture-sized in frames 0-15
// and tracked on its bare forearm 9-27 cm off; the left hand's candidate
// was refused as leading to the other shoulder (the desk joined the
// hands) and a blob on the skin-coloured cabinet's lower edge, at the
// desk's depth, 30 cm beside the hand, was accepted and tracked 81 % of
// the run; at seed 9 both hands were tracked on their forearms' elbow
// ends 10-25 cm off while the light was warm (frames 1-58), the end too
// wide to be a hand. With the hands' box following the face's nr up
// (handSkinFromFace, handSkinMaxShiftDown 0) the desk stays out; the
// tracked hands keep the moved box, since it cuts the desk beside them
// (handSkinCutPct). Asserted at seeds 7 and 9: every promise holds by
// default, and with the fixed box both hands are over 10 cm off.
TEST(TypingE2E, HardDeskKeptOutByTheFacesLightAtSeeds7And9)
{
    hot::eval::EvalOptions fixedBox;
    fixedBox.config.module.handSkinFromFace = false;
    for (const std::uint64_t seed : {7u, 9u}) {
        const hot::eval::Metrics &with = hot::e2e::runOnce("typing", "hard", seed);
        const hot::eval::Metrics without = hot::e2e::runWith("typing", "hard", fixedBox, seed);
        hot::e2e::expectAllHold(with);
        EXPECT_GT(without.rightHand.medianErrorCm, 10.0);
        EXPECT_GT(without.leftHand.medianErrorCm, 10.0);
    }
}
