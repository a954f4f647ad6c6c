// replay.html in Debian's headless Chromium (label `long`): the page's own script runs, and moving
// the slider, opening #record=K and pressing play change what it shows to the record asked for.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "officebot/render/episode_replay.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace officebot::render {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string chromium() {
  for (const char* c : {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (fs::exists(c)) return c;
  }
  return "";
}

// The DOM after the page's scripts ran (Chromium's --dump-dom, virtual time).
std::string dump_dom(const std::string& browser, const fs::path& dir, const std::string& url) {
  const auto r = test::shell(browser + " --headless --no-sandbox --disable-gpu --disable-background-networking "
                                       "--disable-component-update --disable-sync --no-first-run --user-data-dir=" +
                             (dir / "profile").string() + " --virtual-time-budget=10000 --dump-dom '" + url + "' 2>/dev/null");
  return r.output;
}

// "CHECK[...]" written into the DOM by a check script.
std::string check_line(const std::string& dom) {
  const auto at = dom.find("<pre>CHECK[");
  if (at == std::string::npos) return "";
  return dom.substr(at + 5, dom.find(']', at) - at - 4);
}

// What the page shows, as a check script reads it back from the DOM.
constexpr const char* kReadBack =
    "const g=(id)=>document.getElementById(id);"
    "const show=()=>'record='+g('record').textContent+';step='+g('step').textContent+';slider='+g('slider').value+"
    "';frame-step='+g('frame-step').textContent+';module='+g('module').textContent+';left='+g('marker').style.left+"
    "';src='+(g('frame').getAttribute('src')||'').length;"
    "const out=(s)=>{const d=document.createElement('pre');d.textContent='CHE'+'CK['+s+']';document.body.appendChild(d);};";

class ReplayInChromium : public ::testing::Test {
 protected:
  void SetUp() override {
    browser_ = chromium();
    if (browser_.empty()) GTEST_SKIP() << "chromium is not installed";
    dir_ = test::scratch("replay_chromium");
    // A delivery capped at 200 steps, a record every 10th: 20 records.
    const auto r = test::officebot("episode --from 2 --to 1 --max-steps 200 --quiet --replay --replay-every 10 --out " +
                                   (dir_ / "out").string());
    ASSERT_EQ(r.code, 0) << r.output;
    html_ = test::read_file(dir_ / "out/replay.html");
    data_ = replay_data(html_);
    ASSERT_EQ(data_.at("records").size(), 20u);
  }
  // The expected read-back for record k.
  std::string expected(std::size_t k) const {
    const json& r = data_.at("records").at(k);
    // The page sets the marker's left to 100 * its x / the image's width, in percent; Chromium
    // gives a CSS length back with 6 significant digits.
    char left[64];
    std::snprintf(left, sizeof left, "%.6g", 100.0 * r.at("marker")[0].get<double>() / data_.at("office").at("width").get<double>());
    const std::size_t frame_len = std::string("data:image/jpeg;base64,").size() +
                                  data_.at("frames").at(r.at("frame").get<std::size_t>()).get<std::string>().size();
    return "CHECK[record=" + std::to_string(k) + ";step=" + std::to_string(r.at("step").get<long>()) +
           ";slider=" + std::to_string(k) + ";frame-step=" + std::to_string(r.at("frame_step").get<long>()) +
           ";module=" + (r.at("module").get<std::string>().empty() ? "-" : r.at("module").get<std::string>()) +
           ";left=" + left + "%;src=" + std::to_string(frame_len) + "]";
  }
  fs::path page(const std::string& name, const std::string& script) const {
    std::string html = html_;
    html.insert(html.rfind("</body>"), "<script>" + std::string(kReadBack) + script + "</script>");
    return test::write_file(dir_ / name, html);
  }

  std::string browser_;
  fs::path dir_;
  std::string html_;
  json data_;
};

// The slider set to record 3 (as a user drags it: value, then an input event) shows record 3:
// its step (40), its frame, its module and the marker at its pose.
TEST_F(ReplayInChromium, MovingTheSliderShowsTheRecordSet) {
  ASSERT_NE(data_.at("records").at(3).at("step"), data_.at("records").at(0).at("step"));
  const auto file = page("slider.html",
                         "window.addEventListener('load',()=>{const before=show();const s=g('slider');s.value='3';"
                         "s.dispatchEvent(new Event('input'));out(show()+';before-step='+before.split(';')[1].slice(5));});");
  const std::string line = check_line(dump_dom(browser_, dir_, "file://" + file.string()));
  ASSERT_FALSE(line.empty());
  // Before the move the page showed record 0 (step 10).
  EXPECT_EQ(line, expected(3).substr(0, expected(3).size() - 1) + ";before-step=10]");
  // Record 3 is step 40 (every 10th step).
  EXPECT_NE(line.find(";step=40;"), std::string::npos) << line;
}

// #record=K in the address opens record K (links from elsewhere, and a check without a script).
TEST_F(ReplayInChromium, TheAddressOpensARecord) {
  const auto file = page("hash.html", "window.addEventListener('load',()=>out(show()));");
  const std::string line = check_line(dump_dom(browser_, dir_, "file://" + file.string() + "#record=7"));
  EXPECT_EQ(line, expected(7));
  // #step=S opens the record nearest step S: 123 -> step 120, record 11.
  const std::string near = check_line(dump_dom(browser_, dir_, "file://" + file.string() + "#step=123"));
  EXPECT_EQ(near, expected(11));
  // The page without a check script: the step shown in the DOM is record 5's, 60.
  const std::string dom = dump_dom(browser_, dir_, "file://" + (dir_ / "out/replay.html").string() + "#record=5");
  EXPECT_NE(dom.find("<span id=\"step\">60</span>"), std::string::npos) << dom.substr(0, 3000);
}

// Play at 10 records/s: after 1 s of the page's (virtual) time it has moved on by about 10
// records, and stops at the last.
TEST_F(ReplayInChromium, PlayAdvancesTheSlider) {
  const auto file = page("play.html",
                         "window.addEventListener('load',()=>{g('play').click();setTimeout(()=>{const a=show();"
                         "setTimeout(()=>out(a.split(';')[0]+';end-'+show().split(';')[0]+';button='+g('play').textContent),"
                         "3000);},1050);});");
  const std::string line = check_line(dump_dom(browser_, dir_, "file://" + file.string()));
  ASSERT_FALSE(line.empty());
  int after_one_second = -1;
  ASSERT_EQ(std::sscanf(line.c_str(), "CHECK[record=%d;", &after_one_second), 1) << line;
  EXPECT_GE(after_one_second, 9) << line;
  EXPECT_LE(after_one_second, 11) << line;
  EXPECT_NE(line.find(";end-record=19;button=Play]"), std::string::npos) << line;
}

}  // namespace
}  // namespace officebot::render
