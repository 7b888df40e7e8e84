// The table of keys and mouse actions (illum/window/actions.h): the docs list what it says,
// no input is bound twice, every front end has libg3x's keys; and the headless frame count.

#include "illum/window/actions.h"

#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "illum/error.h"
#include "illum/window/headless_run.h"

namespace illum::window {
namespace {

// The Markdown table of the section `heading` of a doc: its lines starting with "|".
std::string tableOf(const std::string& doc, const std::string& heading) {
  std::ifstream in(std::string(ILLUM_SOURCE_DIR) + "/" + doc);
  std::string line, table;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0)
      inside = line.rfind(heading, 0) == 0;
    else if (inside && line.rfind("|", 0) == 0)
      table += line + "\n";
  }
  return table;
}

TEST(Actions, TheViewersDocListsTheTable) {
  EXPECT_EQ(tableOf("docs/viewer.md", "## Mouse and keys"), helpMarkdown(kViewer))
      << "docs/viewer.md's key list must be the generated one (helpMarkdown(kViewer))";
}

TEST(Actions, TheLibg3xDocListsTheTable) {
  EXPECT_EQ(tableOf("docs/g3x.md", "## Mouse and keys"), helpMarkdown(kG3x))
      << "docs/g3x.md's key list must be the generated one (helpMarkdown(kG3x))";
}

TEST(Actions, NoInputIsBoundTwiceInAFrontEnd) {
  for (unsigned fe : {kViewer, kProgram, kG3x}) {
    std::vector<Trigger> seen;
    for (const Binding& b : bindings()) {
      if (!(b.frontEnds & fe)) continue;
      for (const Trigger& t : b.triggers) {
        for (const Trigger& u : seen)
          EXPECT_FALSE(u.input == t.input && u.code == t.code && u.ctrl == t.ctrl)
              << "front end " << fe << ": " << b.inputs << " bound twice";
        seen.push_back(t);
      }
    }
  }
}

TEST(Actions, EveryFrontEndHasLibg3xsKeysAndMouse) {
  for (unsigned fe : {kViewer, kProgram, kG3x}) {
    Match m{};
    ASSERT_TRUE(findKey(GLFW_KEY_ESCAPE, false, fe, m));
    EXPECT_EQ(m.action, Action::Quit);
    ASSERT_TRUE(findKey(GLFW_KEY_Q, true, fe, m));
    EXPECT_EQ(m.action, Action::Quit);
    EXPECT_FALSE(findKey(GLFW_KEY_Q, false, fe, m));  // q alone is not Ctrl+q
    ASSERT_TRUE(findKey(GLFW_KEY_W, true, fe, m));
    EXPECT_EQ(m.action, Action::Background);
    EXPECT_FALSE(m.repeats);
    ASSERT_TRUE(findChar('X', fe, m));
    EXPECT_EQ(m.action, Action::LightXPlus);
    EXPECT_TRUE(m.repeats);  // a held x/X keeps moving the light
    ASSERT_TRUE(findChar('?', fe, m));
    EXPECT_EQ(m.action, Action::Help);
    ASSERT_TRUE(findMouse(Input::Drag, GLFW_MOUSE_BUTTON_LEFT, fe, m));
    EXPECT_EQ(m.action, Action::Orbit);
    ASSERT_TRUE(findMouse(Input::Drag, GLFW_MOUSE_BUTTON_MIDDLE, fe, m));
    EXPECT_EQ(m.action, Action::Pan);
    ASSERT_TRUE(findMouse(Input::Wheel, 0, fe, m));
    EXPECT_EQ(m.action, Action::Zoom);
    ASSERT_TRUE(findMouse(Input::Press, GLFW_MOUSE_BUTTON_RIGHT, fe, m));
    EXPECT_EQ(m.action, Action::MouseMode);
  }
  Match m{};
  // The columns: the probe and `l` are the viewer's, F11 / F12 and Ctrl+m libg3x's.
  EXPECT_TRUE(findMouse(Input::Click, GLFW_MOUSE_BUTTON_LEFT, kViewer, m));
  EXPECT_FALSE(findMouse(Input::Click, GLFW_MOUSE_BUTTON_LEFT, kG3x, m));
  EXPECT_TRUE(findChar('l', kViewer, m));
  EXPECT_FALSE(findChar('l', kG3x, m));  // a program's own key in libg3x
  EXPECT_TRUE(findKey(GLFW_KEY_F12, false, kG3x, m));
  EXPECT_EQ(m.action, Action::Help);
  EXPECT_FALSE(findKey(GLFW_KEY_F12, false, kViewer, m));
  EXPECT_TRUE(findKey(GLFW_KEY_M, true, kG3x, m));
  EXPECT_FALSE(findKey(GLFW_KEY_M, true, kProgram, m));
}

TEST(Actions, HelpTextHasOneLinePerRow) {
  const std::string text = helpText(kG3x);
  EXPECT_EQ(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')),
            helpLines(kG3x).size());
  EXPECT_NE(text.find("Ctrl+m"), std::string::npos);
  EXPECT_EQ(helpText(kViewer).find("Ctrl+m"), std::string::npos);
  for (const HelpLine& l : helpLines(kEvery)) EXPECT_EQ(l.what.rfind(l.brief, 0), 0u);
}

TEST(Actions, CtrlWTurnsTheBackgroundBlackOrWhite) {
  // libg3x's bkg = 1 - bkg on black and white; black or white by brightness otherwise.
  EXPECT_EQ(toggledBackground(glm::vec3(0.0f)), glm::vec3(1.0f));
  EXPECT_EQ(toggledBackground(glm::vec3(1.0f)), glm::vec3(0.0f));
  EXPECT_EQ(toggledBackground(glm::vec3(0.05f, 0.05f, 0.08f)), glm::vec3(1.0f));
  EXPECT_EQ(toggledBackground(glm::vec3(0.9f, 0.8f, 0.7f)), glm::vec3(0.0f));
}

TEST(HeadlessFrames, ReadsOneIntegerInItsRange) {
  const char* name = "ILLUM_TEST_FRAMES";
  unsetenv(name);
  EXPECT_EQ(headlessFrames(name, 1, 7), 7);
  setenv(name, "", 1);
  EXPECT_EQ(headlessFrames(name, 0, 3), 3);
  setenv(name, "12", 1);
  EXPECT_EQ(headlessFrames(name, 1, 1), 12);
  setenv(name, "0", 1);
  EXPECT_EQ(headlessFrames(name, 0, 1), 0);
  EXPECT_THROW(headlessFrames(name, 1, 1), InputError);
  setenv(name, "1000000", 1);
  EXPECT_EQ(headlessFrames(name, 1, 1), kMaxHeadlessFrames);
  for (const char* bad : {"1000001", "-2", "abc", "5x", "99999999999999999999"}) {
    setenv(name, bad, 1);
    try {
      headlessFrames(name, 1, 1);
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                std::string(name) + " must be an integer from 1 to 1000000, got \"" + bad + "\"");
    }
  }
  unsetenv(name);
}

}  // namespace
}  // namespace illum::window
