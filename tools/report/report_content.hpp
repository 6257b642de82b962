#pragma once
// What the report shows, independent of how it is drawn: sections of figures and tables. The data
// behind a figure are CSV files under the report's data/ folder, in SI units; a series scales them
// for display only (rad -> deg, m -> mm, kg -> g).
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace flexarm::report {

struct Series {
  Series(std::string data_, std::string x_, std::string y_, std::string label_, std::string style_ = "line",
         double xScale_ = 1.0, double yScale_ = 1.0, std::string whereColumn_ = "", double whereValue_ = 0.0)
      : data(std::move(data_)), x(std::move(x_)), y(std::move(y_)), label(std::move(label_)), style(std::move(style_)),
        xScale(xScale_), yScale(yScale_), whereColumn(std::move(whereColumn_)), whereValue(whereValue_) {}
  std::string data;  // file name under data/
  std::string x, y;  // column names
  std::string label;
  // "line", "dashed", "dotted", "steps", "squares", "crosses", or "vlines" (a vertical line at each x)
  std::string style = "line";
  double xScale = 1.0, yScale = 1.0;
  // Only the rows whose column `whereColumn` equals `whereValue` (a study's varied parameter).
  std::string whereColumn;
  double whereValue = 0.0;
};

struct Panel {
  Panel(std::string title_, std::string xLabel_, std::string yLabel_, bool logX_ = false, bool logY_ = false,
        std::vector<Series> series_ = {}, double xMax_ = 0.0)
      : title(std::move(title_)), xLabel(std::move(xLabel_)), yLabel(std::move(yLabel_)), logX(logX_), logY(logY_),
        series(std::move(series_)), xMax(xMax_) {}
  std::string title;
  std::string xLabel, yLabel;
  bool logX = false, logY = false;
  std::vector<Series> series;
  double xMax = 0.0;  // in displayed units; 0: the data's extent
};

// A map of z over a grid of x (slowest) and y, with labelled marks (x, y in the displayed units).
struct ContourMap {
  std::string data, x, y, z;
  double xScale = 1.0, yScale = 1.0, zScale = 1.0;
  std::string xLabel, yLabel, zLabel;
  bool logY = false;
  struct Mark {
    double x = 0.0, y = 0.0;
    std::string label;
  };
  std::vector<Mark> marks;
};

struct Figure {
  std::string id;     // file stem: figures/<id>.png and figures/<id>.svg
  std::string title;  // what it shows
  std::string seedFigure;  // the seed figure it corresponds to ("seed 000 figure 2"), or empty
  std::string caption;
  std::vector<std::string> commands;  // what regenerates its data
  std::vector<std::string> dataFiles;
  std::vector<Panel> panels;     // drawn in a grid of `columns`
  int columns = 1;
  std::vector<ContourMap> maps;  // instead of panels, in the same grid
};

struct Table {
  std::string id;
  std::string title;
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> commands;
};

struct Section {
  std::string id;
  std::string title;
  std::string text;  // one paragraph of plain text
  std::vector<Figure> figures;
  std::vector<Table> tables;
};

struct ReportContent {
  std::string title;
  std::vector<std::string> notes;  // how it was made (quick or full, version, duration)
  std::vector<Section> sections;
};

}  // namespace flexarm::report
