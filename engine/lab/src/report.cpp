// report.md and report.html from results.json.
#include "officebot/lab/report.hpp"

#include <cctype>
#include <cstdint>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "figures.hpp"
#include "officebot/lab/files.hpp"
#include "officebot/lab/tables.hpp"
#include "officebot/lab/trials_csv.hpp"

namespace officebot::lab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A table as text cells, written as Markdown or HTML.
struct TextTable {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string note;
};

std::string ci(const json& lo, const json& hi, int decimals = 1) {
  return "[" + format_number(lo, decimals) + ", " + format_number(hi, decimals) + "]";
}

std::string diff_text(const json& d, const json& pct) {
  if (!d.is_number()) return "";
  std::string s = format_number(d);
  if (pct.is_number()) s += " (" + format_number(pct) + " %)";
  return s;
}

// A `compare` table: the variants' means, then the reduction between the two.
void compare_tables(const json& t, const std::string& metric, const std::string& conf, std::vector<TextTable>& out) {
  TextTable a{t.at("title").get<std::string>(),
              {"variant", "n", "mean " + metric, conf, "sd", "min", "max", "paper", "ours - paper"},
              {},
              "Mean over trials; " + conf + " of the mean by Student's t (n - 1 degrees of freedom)."};
  for (const auto& r : t.at("rows")) {
    a.rows.push_back({r.at("variant").get<std::string>(), std::to_string(r.at("n").get<long>()), format_number(r.at("mean")),
                      ci(r.at("ci_low"), r.at("ci_high")), format_number(r.at("sd")), format_number(r.at("min")),
                      format_number(r.at("max")), r.at("paper").is_number() ? format_number(r.at("paper")) : "",
                      diff_text(r.at("difference"), r.at("difference_percent"))});
  }
  out.push_back(std::move(a));
  const json& red = t.at("reduction");
  const std::string how = red.at("paired").get<bool>()
                              ? "paired by seed (trial i of both variants shares its seed), n = " +
                                    std::to_string(red.at("n_baseline").get<long>()) + " pairs"
                              : "unpaired (Welch), n = " + std::to_string(red.at("n_baseline").get<long>()) + " and " +
                                    std::to_string(red.at("n_treatment").get<long>());
  TextTable b{"Reduction of " + metric + " from " + red.at("baseline").get<std::string>() + " to " +
                  red.at("treatment").get<std::string>(),
              {"quantity", "ours", conf, "paper", "ours - paper"},
              {},
              "Reduction = 1 - mean(treatment) / mean(baseline), its CI by the delta method; " + how + "."};
  b.rows.push_back({"reduction (%)", format_number(red.at("percent")), ci(red.at("percent_low"), red.at("percent_high")),
                    red.at("paper_percent").is_number() ? format_number(red.at("paper_percent")) : "",
                    red.at("difference_points").is_number() ? format_number(red.at("difference_points")) + " points" : ""});
  b.rows.push_back({"difference of means (" + metric + ")", format_number(red.at("difference")),
                    ci(red.at("difference_low"), red.at("difference_high")), "", ""});
  out.push_back(std::move(b));
}

// A `summary` table: min, mean, CI, median, 90th percentile, max and sd per variant.
void summary_table(const json& t, const std::string& metric, const std::string& conf, std::vector<TextTable>& out) {
  TextTable a{t.at("title").get<std::string>(),
              {"variant", "n", "min", "mean", conf, "median", "90th pct", "max", "sd", "paper min / mean / max",
               "ours - paper (min / mean / max)"},
              {},
              "min, mean, median, 90th percentile (linear interpolation) and max of " + metric + " over the trials; " +
                  conf + " of the mean by Student's t."};
  for (const auto& r : t.at("rows")) {
    std::string paper, diff;
    if (r.at("paper").is_object()) {
      const json& p = r.at("paper");
      paper = format_number(p.value("min", json())) + " / " + format_number(p.value("mean", json())) + " / " +
              format_number(p.value("max", json()));
      diff = format_number(r.at("difference_min")) + " / " + format_number(r.at("difference_mean")) + " / " +
             format_number(r.at("difference_max"));
    }
    const int digits = t.value("decimals", 1);  // the table's `decimals`: ratios want 3
    a.rows.push_back({r.at("variant").get<std::string>(), std::to_string(r.at("n").get<long>()),
                      format_number(r.at("min"), digits), format_number(r.at("mean"), digits),
                      ci(r.at("ci_low"), r.at("ci_high"), digits), format_number(r.value("median", json()), digits),
                      format_number(r.value("p90", json()), digits), format_number(r.at("max"), digits),
                      format_number(r.at("sd"), digits), paper, diff});
  }
  out.push_back(std::move(a));
}

// A `spread` table: each set, pooled, then how a set's statistics move over the sets.
void spread_tables(const json& t, const std::string& metric, const std::string& conf, std::vector<TextTable>& out) {
  TextTable a{t.at("title").get<std::string>(),
              {"variant", "seed", "n", "min", "mean", conf, "max", "sd"},
              {},
              "Each variant repeats the same trials under its own experiment seed (other rooms, starts and "
              "noise); " + conf + " of the mean by Student's t within the set."};
  for (const auto& r : t.at("rows")) {
    a.rows.push_back({r.at("variant").get<std::string>(), std::to_string(r.at("seed").get<std::uint64_t>()),
                      std::to_string(r.at("n").get<long>()), format_number(r.at("min")), format_number(r.at("mean")),
                      ci(r.at("ci_low"), r.at("ci_high")), format_number(r.at("max")), format_number(r.at("sd"))});
  }
  const json& p = t.at("pooled");
  a.rows.push_back({"all, pooled", "", std::to_string(p.at("n").get<long>()), format_number(p.at("min")),
                    format_number(p.at("mean")), ci(p.at("ci_low"), p.at("ci_high")), format_number(p.at("max")),
                    format_number(p.at("sd"))});
  out.push_back(std::move(a));
  TextTable b{"Spread over the sets of " + metric,
              {"statistic of a set", "sets", "mean over the sets", "sd", "lowest", "highest", "paper (one set)"},
              {},
              "How much a set's min, mean and max move when the same experiment is drawn again under another "
              "seed; sd over the sets (n - 1)."};
  for (const auto& r : t.at("across")) {
    b.rows.push_back({r.at("statistic").get<std::string>(), std::to_string(r.at("sets").get<long>()),
                      format_number(r.at("mean")), format_number(r.at("sd")), format_number(r.at("low")),
                      format_number(r.at("high")), r.at("paper").is_number() ? format_number(r.at("paper")) : ""});
  }
  out.push_back(std::move(b));
}

// An `outcomes` table: the trials by value of the metric.
void outcomes_table(const json& t, const std::string& metric, std::vector<TextTable>& out) {
  TextTable a{t.at("title").get<std::string>(), {"variant", "n"}, {}, "Trials by value of " + metric + "."};
  for (const auto& v : t.at("values")) a.header.push_back(v.get<std::string>());
  a.header.push_back("paper");
  for (const auto& r : t.at("rows")) {
    std::vector<std::string> row{r.at("variant").get<std::string>(), std::to_string(r.at("n").get<long>())};
    for (const auto& v : t.at("values")) row.push_back(std::to_string(r.at("counts").value(v.get<std::string>(), 0)));
    row.push_back(r.at("paper").is_null() ? "" : r.at("paper").dump());
    a.rows.push_back(std::move(row));
  }
  out.push_back(std::move(a));
}

std::vector<TextTable> text_tables(const json& t) {
  const std::string type = t.at("type").get<std::string>();
  const std::string metric = t.at("metric").get<std::string>();
  const std::string conf = format_number(100 * t.at("confidence").get<double>(), 0) + " % CI";
  std::vector<TextTable> out;
  if (type == "compare") {
    compare_tables(t, metric, conf, out);
  } else if (type == "summary") {
    summary_table(t, metric, conf, out);
  } else if (type == "spread") {
    spread_tables(t, metric, conf, out);
  } else {
    outcomes_table(t, metric, out);
  }
  return out;
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string markdown(const TextTable& t) {
  std::ostringstream o;
  o << "**" << t.caption << "**\n\n|";
  for (const auto& h : t.header) o << " " << md_cell(h) << " |";
  o << "\n|";
  for (std::size_t i = 0; i < t.header.size(); ++i) o << (i == 0 ? "---|" : "---:|");
  o << "\n";
  for (const auto& r : t.rows) {
    o << "|";
    for (const auto& c : r) o << " " << md_cell(c) << " |";
    o << "\n";
  }
  if (!t.note.empty()) o << "\n" << t.note << "\n";
  o << "\n";
  return o.str();
}

std::string html(const TextTable& t, const std::string& id) {
  std::ostringstream o;
  o << "<table id=\"" << html_escape(id) << "\">\n<caption>" << html_escape(t.caption) << "</caption>\n<thead><tr>";
  for (const auto& h : t.header) o << "<th>" << html_escape(h) << "</th>";
  o << "</tr></thead>\n<tbody>\n";
  for (const auto& r : t.rows) {
    o << "<tr>";
    for (std::size_t i = 0; i < r.size(); ++i) o << (i == 0 ? "<th scope=\"row\">" : "<td>") << html_escape(r[i]) << (i == 0 ? "</th>" : "</td>");
    o << "</tr>\n";
  }
  o << "</tbody>\n</table>\n";
  if (!t.note.empty()) o << "<p class=\"note\">" << html_escape(t.note) << "</p>\n";
  return o.str();
}

constexpr const char* kCss = R"(body{font-family:sans-serif;max-width:70em;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:1em 0}caption{font-weight:bold;text-align:left;padding:.3em 0}
th,td{border:1px solid #bbb;padding:.25em .6em;text-align:right}th[scope=row],thead th:first-child{text-align:left}
thead th{background:#eee}figure{margin:1.5em 0}img{max-width:100%;border:1px solid #ddd}
video{max-width:100%;border:1px solid #ddd}
.note{color:#555;font-size:.9em}.error{color:#a00}code{background:#f4f4f4;padding:0 .2em}
dl.prov dt{font-weight:bold;margin-top:.4em}dl.prov dd{margin-left:1.5em})";

}  // namespace

std::string base64(std::string_view bytes) {
  static constexpr char k[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += k[(v >> 18) & 63], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += k[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += k[(v >> 18) & 63], out += k[(v >> 12) & 63], out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += k[(v >> 18) & 63], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += '=';
  }
  return out;
}

namespace {

// A discussion's markdown as HTML: paragraphs split on blank lines; a paragraph whose lines all
// start with "- " is a list (continuation lines indented by two spaces join their item).
std::string discussion_html(const std::string& text) {
  std::vector<std::vector<std::string>> paragraphs(1);
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.find_first_not_of(' ') == std::string::npos) {
      if (!paragraphs.back().empty()) paragraphs.emplace_back();
      continue;
    }
    paragraphs.back().push_back(line);
  }
  std::string out;
  for (const auto& p : paragraphs) {
    if (p.empty()) continue;
    if (p.front().rfind("- ", 0) == 0) {
      out += "<ul>\n";
      std::string item;
      for (const auto& line : p) {
        if (line.rfind("- ", 0) == 0) {
          if (!item.empty()) out += "<li>" + html_escape(item) + "</li>\n";
          item = line.substr(2);
        } else {
          item += " " + line.substr(line.find_first_not_of(' '));
        }
      }
      if (!item.empty()) out += "<li>" + html_escape(item) + "</li>\n";
      out += "</ul>\n";
    } else {
      std::string joined;
      for (const auto& line : p) joined += (joined.empty() ? "" : " ") + line;
      out += "<p>" + html_escape(joined) + "</p>\n";
    }
  }
  return out;
}

bool is_video(const std::string& artefact) {
  const auto dot = artefact.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : artefact.substr(dot);
  return ext == ".mp4" || ext == ".avi";
}

// The videos of an experiment's trials, in plan order: embedded where a browser plays them.
void write_videos(const fs::path& dir, const std::vector<const json*>& trials, std::ostream& md, std::ostream& ht) {
  bool any = false;
  for (const json* t : trials) {
    if (!t->contains("artefacts")) continue;
    for (const auto& a : t->at("artefacts")) {
      const std::string name = a.get<std::string>();
      if (!is_video(name)) continue;
      if (!any) md << "**Videos**\n\n", ht << "<h3>Videos</h3>\n";
      any = true;
      const std::string src = "runs/" + t->at("run").get<std::string>() + "/" + name;
      const std::string label = t->at("variant").get<std::string>() + ", trial " + std::to_string(t->at("index").get<long>()) +
                                " (seed " + std::to_string(t->at("seed").get<std::uint64_t>()) + ")";
      const bool mp4 = name.size() > 4 && name.compare(name.size() - 4, 4, ".mp4") == 0;
      const std::string codec = mp4 ? mp4_sample_entry(dir / src) : std::string("MJPG");
      std::string what;
      if (!fs::exists(dir / src)) {
        what = "missing from this folder";
      } else if (codec == "avc1") {
        what = "H.264";
      } else {
        what = (codec.empty() ? std::string("unknown codec") : "codec '" + codec + "'") +
               ": browsers do not play it; open it in a video player";
      }
      md << "- " << label << ": [" << src << "](" << src << ") (" << what << ")\n";
      if (codec == "avc1" && fs::exists(dir / src)) {
        ht << "<figure class=\"video\"><video controls preload=\"metadata\" src=\"" << html_escape(src) << "\"></video><figcaption>"
           << html_escape(label) << ": <a href=\"" << html_escape(src) << "\">" << html_escape(src) << "</a> (H.264)</figcaption></figure>\n";
      } else {
        ht << "<p class=\"video\">" << html_escape(label) << ": <a href=\"" << html_escape(src) << "\">" << html_escape(src) << "</a> (" << html_escape(what)
           << ")</p>\n";
      }
    }
  }
  if (any) md << "\n";
}

// The replay pages of an experiment's trials (replay.html, a trial's `replay: true`), in plan
// order: linked with a path relative to the results folder, like the videos.
void write_replays(const fs::path& dir, const std::vector<const json*>& trials, std::ostream& md, std::ostream& ht) {
  bool any = false;
  for (const json* t : trials) {
    if (!t->contains("artefacts")) continue;
    for (const auto& a : t->at("artefacts")) {
      const std::string name = a.get<std::string>();
      if (name != "replay.html") continue;
      if (!any) md << "**Replays**\n\n", ht << "<h3>Replays</h3>\n<ul class=\"replays\">\n";
      any = true;
      const std::string src = "runs/" + t->at("run").get<std::string>() + "/" + name;
      const std::string label = t->at("variant").get<std::string>() + ", trial " + std::to_string(t->at("index").get<long>()) +
                                " (seed " + std::to_string(t->at("seed").get<std::uint64_t>()) + ")";
      const std::string what = fs::exists(dir / src) ? "a page to scrub through the run" : "missing from this folder";
      md << "- " << label << ": [" << src << "](" << src << ") (" << what << ")\n";
      ht << "<li class=\"replay\">" << html_escape(label) << ": <a href=\"" << html_escape(src) << "\">" << html_escape(src) << "</a> (" << html_escape(what)
         << ")</li>\n";
    }
  }
  if (any) md << "\n", ht << "</ul>\n";
}

}  // namespace

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string mp4_sample_entry(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto u32 = [&](std::size_t at) {
    return (static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at])) << 24) |
           (static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
           (static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
           static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + 3]));
  };
  // Walks the boxes (size, type; size 1: a 64-bit size follows, 0: to the end) down the path
  // moov/trak/mdia/minf/stbl/stsd, so that bytes of the media data are never taken for a box.
  const std::vector<std::string> path{"moov", "trak", "mdia", "minf", "stbl", "stsd"};
  std::size_t begin = 0, end = bytes.size();
  for (const std::string& want : path) {
    bool found = false;
    for (std::size_t at = begin; at + 8 <= end;) {
      std::uint64_t size = u32(at), header = 8;
      if (size == 1) {
        if (at + 16 > end) return "";
        size = (u32(at + 8) << 32) | u32(at + 12), header = 16;
      } else if (size == 0) {
        size = end - at;
      }
      if (size < header || size > end - at) return "";
      if (bytes.compare(at + 4, 4, want) == 0) {
        begin = at + header, end = at + size, found = true;
        break;
      }
      at += size;
    }
    if (!found) return "";
  }
  // stsd: version + flags (4), entry count (4), then the first entry's size (4) and type (4).
  if (begin + 16 > end) return "";
  const std::string entry = bytes.substr(begin + 12, 4);
  for (char c : entry) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != ' ') return "";
  }
  return entry;
}

namespace {

// One experiment's section: its line, tables, figures, videos, replays and discussion (the
// experiment's description when it is not the plan's).
void write_experiment(const Experiment& e, const std::string& plan_description, const json& results,
                      const std::vector<const json*>& trials, const fs::path& dir, const Registry& registry,
                      std::ostringstream& md, std::ostringstream& ht) {
  const json& tables = results.at("tables");
  md << "## " << e.name << "\n\n";
  ht << "<section id=\"experiment-" << html_escape(e.name) << "\">\n<h2>" << html_escape(e.name) << "</h2>\n";
  if (!e.description.empty() && e.description != plan_description) md << e.description << "\n\n", ht << "<p>" << html_escape(e.description) << "</p>\n";
  std::string variants;
  for (const auto& v : e.variants) variants += (variants.empty() ? "" : ", ") + v.name;
  const std::string line = "Kind `" + e.kind + "`, file `" + e.file + "`, seed " + std::to_string(e.seed) + ", " +
                           std::to_string(e.repetitions) + " trial(s) per variant; variants: " + variants + ".";
  md << line << "\n\n";
  ht << "<p>Kind <code>" << html_escape(e.kind) << "</code>, file <code>" << html_escape(e.file) << "</code>, seed " << e.seed << ", "
     << e.repetitions << " trial(s) per variant; variants: " << html_escape(variants) << ".</p>\n";
  for (const auto& t : tables) {
    if (t.at("experiment") != e.name) continue;
    const auto parts = text_tables(t);
    for (std::size_t i = 0; i < parts.size(); ++i) {
      md << markdown(parts[i]);
      ht << html(parts[i], t.at("id").get<std::string>() + (i == 0 ? "" : "-" + std::to_string(i)));
    }
  }
  for (const auto& f : e.figures) {
    const fs::path png = dir / "figures" / (f.id + ".png");
    std::string error;
    try {
      FigureInput input{f, results, trials, dir};
      detail::draw_figure(f, input, registry, png);
    } catch (const std::exception& ex) {
      error = ex.what();
    }
    if (error.empty()) {
      md << "![" << f.title << "](figures/" << f.id << ".png)\n\n*" << f.title << "* (`figures/" << f.id << ".png`)\n\n";
      ht << "<figure id=\"figure-" << html_escape(f.id) << "\"><img src=\"data:image/png;base64," << base64(read_text(png))
         << "\" alt=\"" << html_escape(f.title) << "\"><figcaption>" << html_escape(f.title) << "</figcaption></figure>\n";
    } else {
      md << "**Figure " << f.id << " could not be drawn:** " << error << "\n\n";
      ht << "<p class=\"error\">Figure " << html_escape(f.id) << " could not be drawn: " << html_escape(error) << "</p>\n";
    }
  }
  write_videos(dir, trials, md, ht);
  write_replays(dir, trials, md, ht);
  if (!e.discussion.empty()) {
    md << "**Where ours differ from the paper, and why**\n\n" << e.discussion << (e.discussion.back() == '\n' ? "\n" : "\n\n");
    ht << "<h3>Where ours differ from the paper, and why</h3>\n" << discussion_html(e.discussion);
  }
  ht << "</section>\n";
}

// The provenance section (commit, command, files, seeds, versions, machine, wall time), and the page's end.
void write_provenance(const Plan& plan, const json& prov, std::ostringstream& md, std::ostringstream& ht) {
  md << "## Provenance\n\n";
  ht << "<section id=\"provenance\">\n<h2>Provenance</h2>\n<dl class=\"prov\">\n";
  auto item = [&](const std::string& key, const std::string& value) {
    md << "- **" << key << ":** " << value << "\n";
    ht << "<dt>" << html_escape(key) << "</dt><dd>" << html_escape(value) << "</dd>\n";
  };
  item("commit", prov.value("commit", "unknown"));
  if (prov.contains("command")) item("command", prov.at("command").get<std::string>());
  for (const auto& f : plan.files) item("file " + f.path, "SHA-256 " + f.sha256);
  for (const auto& e : plan.experiments) {
    item("seed of " + e.name, std::to_string(e.seed) + " (trial i runs with Rng(seed).derive(i)), " +
                                  std::to_string(e.repetitions) + " trials per variant");
  }
  if (prov.contains("versions")) {
    std::string v;
    for (const auto& [name, version] : prov.at("versions").items()) v += (v.empty() ? "" : "; ") + name + " " + version.get<std::string>();
    item("versions", v);
  }
  if (prov.contains("machine")) {
    item("machine", prov.at("machine").value("uname", "unknown") + ", " +
                        std::to_string(prov.at("machine").value("nproc", 0)) + " hardware threads");
  }
  if (prov.contains("wall_seconds")) {
    std::string w = format_number(prov.at("wall_seconds").get<double>(), 2) + " s";
    if (prov.contains("jobs")) w += " with " + std::to_string(prov.at("jobs").get<int>()) + " thread(s)";
    if (prov.value("ranks", 1) > 1) w += " on each of " + std::to_string(prov.at("ranks").get<int>()) + " MPI ranks";
    if (prov.contains("resumed")) w += "; " + std::to_string(prov.at("resumed").get<long>()) + " trial(s) kept from an earlier run";
    item("wall time", w);
  }
  if (prov.contains("merged_from")) item("merged from", std::to_string(prov.at("merged_from").size()) + " shard folder(s)");
  if (prov.contains("started_utc")) item("started", prov.at("started_utc").get<std::string>());
  md << "\n";
  ht << "</dl>\n</section>\n</body>\n</html>\n";
}

}  // namespace

void write_report(const fs::path& dir, const Registry& registry) {
  const fs::path results_file = dir / "results.json";
  if (!fs::exists(results_file)) throw std::runtime_error(results_file.string() + " does not exist: no complete run here");
  const json results = json::parse(read_text(results_file));
  if (!results.value("complete", false)) throw std::runtime_error(results_file.string() + " is not complete");
  json prov = json::object();
  if (fs::exists(dir / "provenance.json")) prov = json::parse(read_text(dir / "provenance.json"));
  const Plan plan = Plan::from_json(results.at("plan"));
  std::vector<const json*> all;
  for (const auto& t : results.at("trials")) all.push_back(&t);
  // The flat per-trial table beside results.json, rebuilt with the report.
  write_atomically(dir / "trials.csv", trials_csv(results.at("trials")));

  fs::create_directories(dir / "figures");
  std::ostringstream md, ht;
  md << "# " << plan.name << "\n\n";
  if (!plan.description.empty()) md << plan.description << "\n\n";
  md << all.size() << " trials in " << plan.experiments.size() << " experiment(s); every number below is computed from `results.json`.\n\n";
  ht << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escape(plan.name)
     << "</title>\n<style>" << kCss << "</style>\n</head>\n<body>\n<h1>" << html_escape(plan.name) << "</h1>\n";
  if (!plan.description.empty()) ht << "<p>" << html_escape(plan.description) << "</p>\n";
  ht << "<p>" << all.size() << " trials in " << plan.experiments.size()
     << " experiment(s); every number below is computed from <code>results.json</code>.</p>\n";

  for (const auto& e : plan.experiments) {
    std::vector<const json*> trials;
    for (const json* t : all) {
      if (t->at("experiment") == e.name) trials.push_back(t);
    }
    write_experiment(e, plan.description, results, trials, dir, registry, md, ht);
  }

  write_provenance(plan, prov, md, ht);
  write_atomically(dir / "report.md", md.str());
  write_atomically(dir / "report.html", ht.str());
}

}  // namespace officebot::lab
