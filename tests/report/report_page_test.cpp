// The page builder of report/report_page.hpp: the data block survives any text in it (a "</script>" in a log's
// name must not end the element), the embedded object is the result as given, charts must be aligned, and
// sort_by_x permutes every series alike.
#include "foglab/report/report_page.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "foglab/core/error.hpp"

namespace foglab {
namespace {

std::string data_block(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"foglab-data\">";
  const auto a = html.find(open);
  const auto b = html.find("</script>", a);
  EXPECT_NE(a, std::string::npos);
  EXPECT_NE(b, std::string::npos);
  return html.substr(a + open.size(), b - a - open.size());
}

TEST(ReportPage, DataBlockHoldsTheResultWhateverItsText) {
  ReportPage page;
  page.command = "allan";
  page.title = "foglab allan: </script><script>alert(1)</script>.csv";
  page.result = {{"log", "</script><!-- x.csv"}, {"adev_deg_per_h", {0.1, 1e-300, 123456789.125}}, {"seed", 7}};
  Chart c;
  c.id = "c";
  c.x = {1.0, 2.0};
  c.add("</script>", std::vector<double>{3.0, std::numeric_limits<double>::quiet_NaN()});
  page.charts.push_back(c);
  const std::string html = render_report_html(page);
  const std::string block = data_block(html);
  EXPECT_EQ(block.find('<'), std::string::npos);
  const auto j = nlohmann::ordered_json::parse(block);
  EXPECT_EQ(j["result"], page.result);
  EXPECT_EQ(j["title"], page.title);
  EXPECT_EQ(j["version"], foglab_version());
  EXPECT_TRUE(j["charts"][0]["series"][0]["y"][1].is_null());  // NaN: a gap
  EXPECT_EQ(html.find("<title></script>"), std::string::npos);  // the title is escaped too
}

TEST(ReportPage, MisalignedSeriesIsAnInternalError) {
  ReportPage page;
  Chart c;
  c.id = "c";
  c.x = {1.0, 2.0, 3.0};
  c.add("short", std::vector<double>{1.0, 2.0});
  page.charts.push_back(c);
  EXPECT_THROW((void)render_report_html(page), InternalError);
}

TEST(ReportPage, SortByXPermutesEverySeriesAlike) {
  Chart c;
  c.x = {3.0, 1.0, 2.0};
  ChartSeries& s = c.add("y", std::vector<double>{30.0, 10.0, 20.0});
  s.min = {29.0, 9.0, 19.0};
  s.max = {31.0, 11.0, 21.0};
  c.add("z", std::vector<double>{-3.0, -1.0, -2.0});
  sort_by_x(c);
  EXPECT_EQ(c.x, (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(c.series[0].y, (std::vector<double>{10.0, 20.0, 30.0}));
  EXPECT_EQ(c.series[0].min, (std::vector<double>{9.0, 19.0, 29.0}));
  EXPECT_EQ(c.series[0].max, (std::vector<double>{11.0, 21.0, 31.0}));
  EXPECT_EQ(c.series[1].y, (std::vector<double>{-1.0, -2.0, -3.0}));
}

}  // namespace
}  // namespace foglab
