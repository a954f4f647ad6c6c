#include "officebot/render/episode_replay.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "officebot/render/episode_video.hpp"
#include "officebot/lab/report.hpp"
#include "officebot/render/top_down.hpp"

namespace officebot::render {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

constexpr double kMillimetre = 1e3;   // poses to 1 mm, headings to 1 mrad: the page needs no more
constexpr double kActivation = 1e3;   // activations to 3 decimals, as trace.csv prints them
constexpr const char* kDataId = "replay-data";
constexpr std::size_t kLegendSubgoals = 20;  // legend lines beside a 600 px map

double rounded(double v, double scale) { return std::round(v * scale) / scale; }

// JSON inside <script>: '<' only occurs in strings, where \u003c is the same character, so no
// "</script>" or "<!--" in a record (an event's text, a title) can end the element early.
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (char c : json) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

// An RGB image as a PNG or JPEG file's bytes, through OpenCV's imencode.
std::string encode(const Image& img, const char* extension, const std::vector<int>& params) {
  const cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<std::uint8_t*>(img.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(extension, bgr, bytes, params)) throw std::runtime_error(std::string("replay: cannot encode ") + extension);
  return {bytes.begin(), bytes.end()};
}

// The page around the data: inline CSS and JS only (docs/episode.md, "The replay").
constexpr const char* kCss = R"(body{font-family:sans-serif;margin:1em auto;max-width:90em;padding:0 1em;color:#222}
h1{font-size:1.3em}h2{font-size:1.05em;margin:1em 0 .4em}
.controls{display:flex;gap:.8em;align-items:center;flex-wrap:wrap;margin:.6em 0}
#slider{flex:1;min-width:20em}.controls output,.controls span{font-variant-numeric:tabular-nums}
.panes{display:flex;gap:1.2em;flex-wrap:wrap;align-items:flex-start}
.map{position:relative;display:inline-block;max-width:100%}.map img{display:block;max-width:100%;border:1px solid #ddd}
#marker{position:absolute;width:14px;height:14px;margin:-9px 0 0 -9px;border:2px solid #111;border-radius:50%;
background:#fff;box-shadow:0 0 0 2px #fff;pointer-events:none}
#marker::after{content:"";position:absolute;left:7px;top:6px;width:14px;height:2px;background:#d22}
#marker.held{background:#f90}
.side{min-width:22em}#frame{width:320px;height:240px;image-rendering:pixelated;border:1px solid #ddd;background:#333;display:block}
table{border-collapse:collapse}th,td{border:1px solid #ccc;padding:.15em .5em;text-align:left;vertical-align:top}
th{background:#f2f2f2;font-weight:normal;color:#555}
#propositions{display:flex;flex-wrap:wrap;gap:.3em;padding:0;list-style:none}
#propositions li{padding:.1em .45em;border-radius:.3em;font-size:.85em}
#propositions li.true{background:#2a7;color:#fff}#propositions li.false{background:#eee;color:#888}
#activations{display:flex;flex-wrap:wrap;gap:1em;align-items:flex-start}
#activations table{font-size:.85em}#activations td.value{text-align:right;font-variant-numeric:tabular-nums;width:4em}
#activations td.bar{width:8em}#activations td.bar div{height:.7em;background:#48c}
#activations tr.executable th{color:#111}#activations tr.selected th,#activations tr.selected td{background:#ffe9a8}
#activations table.idle{opacity:.45}.note{color:#666;font-size:.85em}
)";

constexpr const char* kScript = R"JS((function () {
  'use strict';
  const D = JSON.parse(document.getElementById('replay-data').textContent);
  const R = D.records;
  const $ = (id) => document.getElementById(id);
  const slider = $('slider'), play = $('play'), marker = $('marker'), frame = $('frame');
  slider.max = String(R.length - 1);
  $('count').textContent = String(R.length - 1);
  // The propositions: one chip each, coloured by truth.
  const chips = D.propositions.map((name) => {
    const li = document.createElement('li');
    li.textContent = name;
    $('propositions').appendChild(li);
    return li;
  });
  // The activations: a table per module, a row per behaviour.
  const tables = {};
  for (const [module, names] of Object.entries(D.modules)) {
    const table = document.createElement('table');
    const caption = document.createElement('caption');
    caption.textContent = module;
    table.appendChild(caption);
    const rows = names.map((name) => {
      const tr = document.createElement('tr');
      const th = document.createElement('th'), value = document.createElement('td'), bar = document.createElement('td');
      th.textContent = name;
      value.className = 'value';
      bar.className = 'bar';
      bar.appendChild(document.createElement('div'));
      tr.append(th, value, bar);
      table.appendChild(tr);
      return { tr, value, bar: bar.firstChild };
    });
    $('activations').appendChild(table);
    tables[module] = { table, rows };
  }
  const text = (id, v) => { $(id).textContent = (v === '' || v === null || v === undefined) ? '-' : String(v); };
  function show(index) {
    const i = Math.max(0, Math.min(R.length - 1, Math.round(Number(index)) || 0));
    const r = R[i];
    slider.value = String(i);
    text('record', i);
    text('step', r.step);
    text('time', r.time.toFixed(2));
    marker.style.left = (100 * r.marker[0] / D.office.width) + '%';
    marker.style.top = (100 * r.marker[1] / D.office.height) + '%';
    marker.style.transform = 'rotate(' + (-r.pose[2]) + 'rad)';
    marker.className = r.held ? 'held' : '';
    if (r.frame === null) {
      frame.removeAttribute('src');
      text('frame-step', '');
    } else {
      frame.src = 'data:image/jpeg;base64,' + D.frames[r.frame];
      text('frame-step', r.frame_step);
    }
    text('subgoal', r.subgoal);
    text('module', r.module);
    text('behaviour', r.behaviour);
    text('why', r.why);
    text('room', r.room + ' (believed ' + r.believed_room + ')');
    text('held', r.held ? 'yes' : 'no');
    const truth = new Set(r.true);
    chips.forEach((li, k) => { li.className = truth.has(k) ? 'true' : 'false'; });
    let top = 1e-9;
    for (const a of Object.values(r.activations)) for (const v of a.values) top = Math.max(top, Math.abs(v));
    for (const [module, t] of Object.entries(tables)) {
      const a = r.activations[module];
      t.table.className = a ? '' : 'idle';
      t.rows.forEach((row, b) => {
        const v = a ? a.values[b] : null;
        row.value.textContent = v === null ? '-' : v.toFixed(3);
        row.bar.style.width = v === null ? '0' : (100 * Math.max(0, v) / top) + '%';
        row.tr.className = !a ? '' : (a.selected === b ? 'selected ' : '') + (a.executable.includes(b) ? 'executable' : '');
      });
    }
    const events = $('events');
    events.textContent = '';
    for (const [step, what] of r.events) {
      const li = document.createElement('li');
      li.textContent = step + ': ' + what;
      events.appendChild(li);
    }
    if (r.events.length === 0) events.textContent = '-';
  }
  slider.addEventListener('input', () => show(slider.value));
  let timer = null;
  const stop = () => { clearInterval(timer); timer = null; play.textContent = 'Play'; };
  play.addEventListener('click', () => {
    if (timer !== null) { stop(); return; }
    if (Number(slider.value) >= R.length - 1) show(0);
    play.textContent = 'Pause';
    timer = setInterval(() => {
      if (Number(slider.value) >= R.length - 1) { stop(); return; }
      show(Number(slider.value) + 1);
    }, 1000 / Number($('speed').value));
  });
  $('speed').addEventListener('change', () => { if (timer !== null) { stop(); play.click(); } });
  // #record=K opens record K; #step=S the record nearest step S.
  function fromHash() {
    const k = /record=(\d+)/.exec(location.hash);
    if (k) return Number(k[1]);
    const s = /step=(\d+)/.exec(location.hash);
    if (!s) return 0;
    let best = 0;
    R.forEach((r, i) => { if (Math.abs(r.step - s[1]) < Math.abs(R[best].step - s[1])) best = i; });
    return best;
  }
  window.addEventListener('hashchange', () => show(fromHash()));
  show(fromHash());
})();
)JS";

}  // namespace

struct EpisodeReplay::Impl {
  const world::World& world;
  ReplayOptions options;

  ordered_json records = ordered_json::array();
  std::vector<std::string> frames;        // base64 JPEG
  long last_frame_step = -1;              // the step the last stored frame was taken at
  std::vector<robot::Pose2> record_poses;  // for the markers, mapped when the page is made
  ordered_json propositions = ordered_json::array();
  ordered_json modules = ordered_json::object();
  bool vocabulary_known = false;
  ordered_json events = ordered_json::array();  // since the last record: [step, text]
  long steps = 0;
  double step_length = 0;

  // The path, as trajectory.png draws it: every step's position, segments coloured by sub-goal.
  std::vector<Eigen::Vector2d> path;
  std::vector<int> path_subgoal;
  std::vector<std::pair<std::string, long>> subgoals;  // label, first step
  std::string subgoal_label;

  Impl(const world::World& w, const ReplayOptions& o) : world(w), options(o) {
    if (options.every < 1) throw std::invalid_argument("ReplayOptions::every must be at least 1");
    if (options.camera_every < 1) throw std::invalid_argument("ReplayOptions::camera_every must be at least 1");
    if (options.jpeg_quality < 0 || options.jpeg_quality > 100) {
      throw std::invalid_argument("ReplayOptions::jpeg_quality must be in 0..100");
    }
  }

  void learn_vocabulary(const behaviour::ModuleSet& set) {
    for (const auto& p : set.vocabulary().propositions.all()) propositions.push_back(p.name);
    for (std::size_t m = 0; m < set.modules().size(); ++m) {
      const auto& mod = set.module(m);
      ordered_json names = ordered_json::array();
      for (std::size_t b = 0; b < set.report(m).behaviours.size(); ++b) {
        names.push_back(mod.network.behaviour(static_cast<behaviour::BehaviourId>(b)).name);
      }
      modules[mod.name()] = names;
    }
    vocabulary_known = true;
  }

  void on_step(const sim::DeliveryRecord& r) {
    steps = r.step;
    if (r.step > 0 && step_length == 0) step_length = r.time / static_cast<double>(r.step);
    if (!r.subgoal.empty() && r.subgoal != subgoal_label) subgoals.emplace_back(r.subgoal, r.step);
    subgoal_label = r.subgoal;
    if (!path.empty()) path_subgoal.push_back(r.subgoal.empty() ? -1 : static_cast<int>(subgoals.size()) - 1);
    path.emplace_back(r.pose.x, r.pose.y);
    for (const auto& e : r.events) events.push_back({r.step, e});
    if (r.step % options.every == 0 || r.last) record(r);
  }

  void record(const sim::DeliveryRecord& r) {
    if (r.modules != nullptr && !vocabulary_known) learn_vocabulary(*r.modules);
    ordered_json rec;
    rec["step"] = r.step;
    rec["time"] = rounded(r.time, 1e3);
    rec["pose"] = {rounded(r.pose.x, kMillimetre), rounded(r.pose.y, kMillimetre), rounded(r.pose.theta, kMillimetre)};
    rec["room"] = r.room;
    rec["believed_room"] = r.believed_room;
    rec["held"] = r.held;
    rec["subgoal"] = r.subgoal;
    rec["module"] = r.module;
    rec["behaviour"] = r.behaviour;
    rec["why"] = r.why;
    // The propositions that held (indices into "propositions"), derived ones included.
    ordered_json truth = ordered_json::array();
    ordered_json acts = ordered_json::object();
    if (r.modules != nullptr) {
      const auto& set = *r.modules;
      const auto values = set.propositions().values();
      for (std::size_t p = 0; p < values.size(); ++p) {
        if (values[p] != 0) truth.push_back(p);
      }
      // Every module that ran this step (as trace.csv's activations column: not an idle task module).
      for (std::size_t m = 0; m < set.modules().size(); ++m) {
        const auto& mod = set.module(m);
        if (mod.role == behaviour::ModuleRole::Task && set.active_task() != m) continue;
        const auto& report = set.report(m);
        ordered_json values_json = ordered_json::array();
        ordered_json executable = ordered_json::array();
        for (std::size_t b = 0; b < report.behaviours.size(); ++b) {
          values_json.push_back(rounded(report.behaviours[b].activation, kActivation));
          if (report.behaviours[b].executable) executable.push_back(b);
        }
        acts[mod.name()] = {{"values", values_json},
                            {"executable", executable},
                            {"selected", report.selected ? ordered_json(*report.selected) : ordered_json(nullptr)}};
      }
    }
    rec["true"] = truth;
    rec["activations"] = acts;
    rec["events"] = std::exchange(events, ordered_json::array());
    // The frame perception last got: taken at this step or at the last camera step before it.
    const long frame_step = r.step - (r.step - 1) % options.camera_every;
    if (frame_step != last_frame_step && r.frame != nullptr && !r.frame->empty()) {
      frames.push_back(lab::base64(encode(*r.frame, ".jpg", {cv::IMWRITE_JPEG_QUALITY, options.jpeg_quality})));
      last_frame_step = frame_step;
    }
    if (frames.empty()) {
      rec["frame"] = nullptr;
      rec["frame_step"] = nullptr;
    } else {
      rec["frame"] = frames.size() - 1;
      rec["frame_step"] = last_frame_step;
    }
    records.push_back(std::move(rec));
    record_poses.push_back(r.pose);
  }

  std::string html() {
    // The office from above with the whole path, as officebot episode's trajectory.png.
    render::TopDownOptions figure_options;
    figure_options.legend_width = 340;
    render::TopDownFigure figure(world.office(), figure_options);
    render::Trajectory line{options.title.empty() ? "path" : options.title, path, {0.1f, 0.1f, 0.1f}, {}};
    for (int s : path_subgoal) {
      line.segment_colours.push_back(s < 0 ? world::Rgb{0.1f, 0.1f, 0.1f} : subgoal_colour(static_cast<std::size_t>(s)));
    }
    std::vector<render::Trajectory> paths{line};
    // One legend entry per sub-goal while they fit beside the map (a Table 1 episode has 26).
    for (std::size_t s = 0; s < subgoals.size() && subgoals.size() <= kLegendSubgoals; ++s) {
      paths.push_back({subgoals[s].first + " (step " + std::to_string(subgoals[s].second) + ")", {}, subgoal_colour(s), {}});
    }
    const Image office = figure.render(path.size() >= 2 ? paths : std::vector<render::Trajectory>{}, world.scene(),
                                       world.office().name + (options.title.empty() ? "" : ": " + options.title));
    // The robot's marker per record, in the image's pixels.
    for (std::size_t i = 0; i < records.size(); ++i) {
      const Eigen::Vector2d px = figure.view().to_pixel({record_poses[i].x, record_poses[i].y});
      records[i]["marker"] = {rounded(px.x(), 10.0), rounded(px.y(), 10.0)};
    }

    ordered_json data;
    data["format"] = kReplayFormat;
    data["title"] = options.title;
    data["office"] = {{"name", world.office().name}, {"width", office.width}, {"height", office.height}};
    data["steps"] = steps;
    data["step_length_s"] = rounded(step_length, 1e6);
    data["every"] = options.every;
    data["camera_every"] = options.camera_every;
    data["propositions"] = propositions;
    data["modules"] = modules;
    data["records"] = records;
    data["frames"] = frames;

    const std::string title = options.title.empty() ? "replay" : "replay: " + options.title;
    std::string page;
    page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + lab::html_escape(title) +
            "</title>\n<style>" + kCss + "</style>\n</head>\n<body>\n";
    page += "<h1>" + lab::html_escape("Replay: " + (options.title.empty() ? std::string("episode") : options.title) + ", " +
                                 world.office().name) +
            "</h1>\n";
    page += "<p class=\"note\">" + std::to_string(records.size()) + " records of " + std::to_string(steps) +
            " steps (one every " + std::to_string(options.every) + " steps and at the last), " + std::to_string(frames.size()) +
            " camera frames. <code>#record=K</code> or <code>#step=S</code> after the file name opens a record.</p>\n";
    page += "<div class=\"controls\"><button id=\"play\" type=\"button\">Play</button>"
            "<label>speed <select id=\"speed\"><option value=\"5\">5</option><option value=\"10\" selected>10</option>"
            "<option value=\"25\">25</option><option value=\"50\">50</option></select> records/s</label>"
            "<input id=\"slider\" type=\"range\" min=\"0\" max=\"" +
            std::to_string(records.empty() ? 0 : records.size() - 1) +
            "\" value=\"0\" step=\"1\" aria-label=\"record\">"
            "<span>record <span id=\"record\">0</span> of 0..<span id=\"count\">0</span></span>"
            "<span>step <span id=\"step\">-</span></span><span>t <span id=\"time\">-</span> s</span></div>\n";
    page += "<div class=\"panes\">\n<div class=\"map\"><img id=\"office\" alt=\"the office from above with the path\" src=\"data:image/png;base64," +
            lab::base64(encode(office, ".png", {cv::IMWRITE_PNG_COMPRESSION, 9})) + "\"><div id=\"marker\"></div></div>\n";
    page += "<div class=\"side\"><img id=\"frame\" alt=\"camera frame\"><p class=\"note\">camera frame of step "
            "<span id=\"frame-step\">-</span> (as perception got it)</p>\n<table>\n"
            "<tr><th>sub-goal</th><td id=\"subgoal\">-</td></tr>\n<tr><th>module</th><td id=\"module\">-</td></tr>\n"
            "<tr><th>behaviour</th><td id=\"behaviour\">-</td></tr>\n<tr><th>why</th><td id=\"why\">-</td></tr>\n"
            "<tr><th>room</th><td id=\"room\">-</td></tr>\n<tr><th>holding</th><td id=\"held\">-</td></tr>\n</table>\n"
            "<h2>Events since the previous record</h2><ul id=\"events\"></ul></div>\n</div>\n";
    page += "<h2>Propositions (green: true)</h2><ul id=\"propositions\"></ul>\n";
    page += "<h2>Activations (highlighted: selected; dimmed: a module that did not run)</h2><div id=\"activations\"></div>\n";
    page += "<script type=\"application/json\" id=\"" + std::string(kDataId) + "\">" + script_safe(data.dump()) + "</script>\n";
    page += "<script>" + std::string(kScript) + "</script>\n</body>\n</html>\n";
    return page;
  }
};

EpisodeReplay::EpisodeReplay(const world::World& world, const ReplayOptions& options)
    : impl_(std::make_unique<Impl>(world, options)) {}
EpisodeReplay::~EpisodeReplay() = default;
EpisodeReplay::EpisodeReplay(EpisodeReplay&&) noexcept = default;
EpisodeReplay& EpisodeReplay::operator=(EpisodeReplay&&) noexcept = default;

void EpisodeReplay::on_step(const sim::DeliveryRecord& record) { impl_->on_step(record); }
std::string EpisodeReplay::html() { return impl_->html(); }
long EpisodeReplay::records() const noexcept { return static_cast<long>(impl_->records.size()); }
long EpisodeReplay::frames() const noexcept { return static_cast<long>(impl_->frames.size()); }
const ReplayOptions& EpisodeReplay::options() const noexcept { return impl_->options; }

std::uintmax_t EpisodeReplay::write(const fs::path& file) {
  const std::string page = html();
  const fs::path tmp = file.parent_path() / ("." + file.filename().string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << page;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, file);
  return page.size();
}

nlohmann::json replay_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"" + std::string(kDataId) + "\">";
  const auto at = html.find(open);
  if (at == std::string::npos) throw std::runtime_error("not a replay page: no " + open);
  const auto begin = at + open.size();
  const auto end = html.find("</script>", begin);
  if (end == std::string::npos) throw std::runtime_error("not a replay page: its data has no </script>");
  nlohmann::json data = nlohmann::json::parse(html.substr(begin, end - begin));
  if (data.value("format", "") != kReplayFormat) {
    throw std::runtime_error("not a replay page: format '" + data.value("format", "") + "', expected " + kReplayFormat);
  }
  return data;
}

}  // namespace officebot::render
