// parse_shader_spec: the FILE.sl[:name=value,…] argument of --light, --displacement and
// --atmosphere.
#include "tools/group_options.h"

#include <gtest/gtest.h>

namespace sljit::cli {
namespace {

using Settings = std::vector<std::pair<std::string, std::string>>;

TEST(ShaderSpec, FileAlone) {
    ShaderSpec spec;
    std::string error;
    ASSERT_TRUE(parse_shader_spec("lights/pointlight.sl", spec, error));
    EXPECT_EQ(spec.path, "lights/pointlight.sl");
    EXPECT_TRUE(spec.settings.empty());
    ASSERT_TRUE(parse_shader_spec("a:b/spot", spec, error)); // no ".sl:": all of it is the path
    EXPECT_EQ(spec.path, "a:b/spot");
}

TEST(ShaderSpec, SettingsAndTriples) {
    ShaderSpec spec;
    std::string error;
    ASSERT_TRUE(parse_shader_spec("spot.sl:intensity=4,from=0,1,0,coneangle=0.5,name=a b", spec, error));
    EXPECT_EQ(spec.path, "spot.sl");
    EXPECT_EQ(spec.settings, (Settings{{"intensity", "4"}, {"from", "0,1,0"}, {"coneangle", "0.5"},
                                       {"name", "a b"}}));
    ASSERT_TRUE(parse_shader_spec("spot.sl:", spec, error));
    EXPECT_TRUE(spec.settings.empty());
    ASSERT_TRUE(parse_shader_spec("spot.sl:__category=", spec, error)); // an empty string value
    EXPECT_EQ(spec.settings, (Settings{{"__category", ""}}));
}

TEST(ShaderSpec, BadItems) {
    ShaderSpec spec;
    std::string error;
    EXPECT_FALSE(parse_shader_spec("spot.sl:4", spec, error));
    EXPECT_NE(error.find("'4' in 'spot.sl:4' is not name=value"), std::string::npos) << error;
    EXPECT_FALSE(parse_shader_spec("spot.sl:=4", spec, error));
}

} // namespace
} // namespace sljit::cli
