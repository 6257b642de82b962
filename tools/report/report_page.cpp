#include "tools/report/report_page.hpp"

#include <cmath>
#include <sstream>

#include "common/number_text.hpp"

namespace flexarm::report {
namespace {

std::string json(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += ' ';
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string json(double value) { return std::isfinite(value) ? shortestNumber(value) : "null"; }
std::string json(bool value) { return value ? "true" : "false"; }

std::string seriesJson(const Series& s) {
  std::ostringstream o;
  o << "{\"data\":" << json(s.data) << ",\"x\":" << json(s.x) << ",\"y\":" << json(s.y) << ",\"label\":" << json(s.label)
    << ",\"style\":" << json(s.style) << ",\"xScale\":" << json(s.xScale) << ",\"yScale\":" << json(s.yScale);
  if (!s.whereColumn.empty()) o << ",\"where\":{\"column\":" << json(s.whereColumn) << ",\"value\":" << json(s.whereValue) << "}";
  o << "}";
  return o.str();
}

std::string panelJson(const Panel& p) {
  std::ostringstream o;
  o << "{\"title\":" << json(p.title) << ",\"xLabel\":" << json(p.xLabel) << ",\"yLabel\":" << json(p.yLabel)
    << ",\"logX\":" << json(p.logX) << ",\"logY\":" << json(p.logY) << ",\"xMax\":" << json(p.xMax)
    << ",\"series\":[";
  for (std::size_t i = 0; i < p.series.size(); ++i) o << (i ? "," : "") << seriesJson(p.series[i]);
  o << "]}";
  return o.str();
}

std::string contourJson(const ContourMap& c) {
  std::ostringstream o;
  o << "{\"data\":" << json(c.data) << ",\"x\":" << json(c.x) << ",\"y\":" << json(c.y) << ",\"z\":" << json(c.z)
    << ",\"xScale\":" << json(c.xScale) << ",\"yScale\":" << json(c.yScale) << ",\"zScale\":" << json(c.zScale)
    << ",\"xLabel\":" << json(c.xLabel) << ",\"yLabel\":" << json(c.yLabel) << ",\"zLabel\":" << json(c.zLabel)
    << ",\"logY\":" << json(c.logY) << ",\"marks\":[";
  for (std::size_t i = 0; i < c.marks.size(); ++i)
    o << (i ? "," : "") << "{\"x\":" << json(c.marks[i].x) << ",\"y\":" << json(c.marks[i].y)
      << ",\"label\":" << json(c.marks[i].label) << "}";
  o << "]}";
  return o.str();
}

}  // namespace

std::string figureManifestJson(const ReportContent& content) {
  std::ostringstream o;
  o << "{\"figures\":[\n";
  bool first = true;
  for (const Section& section : content.sections) {
    for (const Figure& f : section.figures) {
      o << (first ? "" : ",\n") << "{\"id\":" << json(f.id) << ",\"title\":" << json(f.title)
        << ",\"columns\":" << f.columns << ",\"panels\":[";
      for (std::size_t i = 0; i < f.panels.size(); ++i) o << (i ? "," : "") << panelJson(f.panels[i]);
      o << "]";
      o << ",\"maps\":[";
      for (std::size_t i = 0; i < f.maps.size(); ++i) o << (i ? "," : "") << contourJson(f.maps[i]);
      o << "]";
      o << "}";
      first = false;
    }
  }
  o << "\n]}\n";
  return o.str();
}

std::string escapeHtml(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string reportPageHtml(const ReportContent& content) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n<title>" << escapeHtml(content.title)
    << "</title>\n<style>\n"
       "body{font-family:sans-serif;max-width:70em;margin:2em auto;padding:0 1em;line-height:1.4;color:#222}\n"
       "figure{margin:2em 0;border-top:1px solid #ccc;padding-top:1em}\nimg{max-width:100%}\n"
       "figcaption{font-size:0.95em}\npre{background:#f4f4f4;padding:0.5em;overflow-x:auto;font-size:0.85em}\n"
       "table{border-collapse:collapse;margin:1em 0;font-size:0.9em}\n"
       "td,th{border:1px solid #bbb;padding:0.2em 0.6em;text-align:right}\nth{background:#eee}\n"
       ".seed{color:#555;font-style:italic}\n</style>\n</head>\n<body>\n<h1>"
    << escapeHtml(content.title) << "</h1>\n";
  for (const std::string& note : content.notes) o << "<p>" << escapeHtml(note) << "</p>\n";
  o << "<ul>\n";
  for (const Section& s : content.sections)
    o << "<li><a href=\"#" << escapeHtml(s.id) << "\">" << escapeHtml(s.title) << "</a></li>\n";
  o << "</ul>\n";
  for (const Section& s : content.sections) {
    o << "<h2 id=\"" << escapeHtml(s.id) << "\">" << escapeHtml(s.title) << "</h2>\n";
    if (!s.text.empty()) o << "<p>" << escapeHtml(s.text) << "</p>\n";
    for (const Table& t : s.tables) {
      o << "<h3 id=\"" << escapeHtml(t.id) << "\">" << escapeHtml(t.title) << "</h3>\n<table>\n<tr>";
      for (const std::string& h : t.header) o << "<th>" << escapeHtml(h) << "</th>";
      o << "</tr>\n";
      for (const auto& row : t.rows) {
        o << "<tr>";
        for (const std::string& cell : row) o << "<td>" << escapeHtml(cell) << "</td>";
        o << "</tr>\n";
      }
      o << "</table>\n";
      if (!t.caption.empty()) o << "<p>" << escapeHtml(t.caption) << "</p>\n";
      for (const std::string& c : t.commands) o << "<pre>" << escapeHtml(c) << "</pre>\n";
    }
    for (const Figure& f : s.figures) {
      const std::string png = "figures/" + f.id + ".png", svg = "figures/" + f.id + ".svg";
      o << "<figure id=\"" << escapeHtml(f.id) << "\">\n<a href=\"" << escapeHtml(svg) << "\"><img src=\""
        << escapeHtml(png) << "\" alt=\"" << escapeHtml(f.title) << "\"/></a>\n<figcaption><b>" << escapeHtml(f.title)
        << "</b>";
      if (!f.seedFigure.empty()) o << " <span class=\"seed\">(" << escapeHtml(f.seedFigure) << ")</span>";
      o << "<br/>" << escapeHtml(f.caption) << "<br/>Figure: <a href=\"" << escapeHtml(png) << "\">PNG</a>, <a href=\""
        << escapeHtml(svg) << "\">SVG</a>. Data:";
      for (const std::string& d : f.dataFiles) o << " <a href=\"data/" << escapeHtml(d) << "\">" << escapeHtml(d) << "</a>";
      o << ". Regenerate the data with:\n";
      for (const std::string& c : f.commands) o << "<pre>" << escapeHtml(c) << "</pre>\n";
      o << "</figcaption>\n</figure>\n";
    }
  }
  o << "</body>\n</html>\n";
  return o.str();
}

}  // namespace flexarm::report
