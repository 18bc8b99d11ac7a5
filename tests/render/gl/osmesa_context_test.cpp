// OSMesa is loaded at run time (render/gl/osmesa_context.h): the real library gives its four
// entry points; a library that is not there, or is not OSMesa, gives an error that says GL
// is unavailable and names the way out. The whole-program path (the variable, a render
// command failing, the Cairo backend still working) is tested in tests/cli/.

#include "render/gl/osmesa_context.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace loopscope {
namespace {

TEST(OsMesaLibrary, TheInstalledLibraryHasTheFourEntryPoints) {
  OsMesaLibrary library;
  const Status s = load_osmesa_library(kOsMesaLibrary, &library);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_NE(library.create_context_attribs, nullptr);
  EXPECT_NE(library.make_current, nullptr);
  EXPECT_NE(library.get_proc_address, nullptr);
  EXPECT_NE(library.destroy_context, nullptr);
  EXPECT_NE(library.get_proc_address("glGetString"), nullptr);
}

TEST(OsMesaLibrary, AMissingLibraryIsNoGlAndPointsToCairo) {
  OsMesaLibrary library;
  const Status s = load_osmesa_library("libOSMesa-not-installed.so.0", &library);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(),
            "OpenGL is not available: cannot load OSMesa (libOSMesa-not-installed.so.0: cannot "
            "open shared object file: No such file or directory): use --backend cairo, which "
            "needs no GL");
  EXPECT_EQ(library.create_context_attribs, nullptr) << "untouched on failure";
}

TEST(OsMesaLibrary, ALibraryThatIsNotOsMesaNamesTheMissingEntryPoint) {
  OsMesaLibrary library;
  const Status s = load_osmesa_library("libz.so.1", &library);  // loads, but is zlib
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(),
            "OpenGL is not available: libz.so.1 has no OSMesaCreateContextAttribs (not "
            "OSMesa?): use --backend cairo, which needs no GL");
}

TEST(OsMesaLibrary, TheVariableNamesTheLibraryToLoad) {
  const char* old = std::getenv("LOOPSCOPE_OSMESA_LIBRARY");
  const std::string saved = old ? old : "";
  ::unsetenv("LOOPSCOPE_OSMESA_LIBRARY");
  EXPECT_EQ(osmesa_library_name(), kOsMesaLibrary);
  ::setenv("LOOPSCOPE_OSMESA_LIBRARY", "", 1);
  EXPECT_EQ(osmesa_library_name(), kOsMesaLibrary) << "empty: the default";
  ::setenv("LOOPSCOPE_OSMESA_LIBRARY", "/opt/mesa/libOSMesa.so.8", 1);
  EXPECT_EQ(osmesa_library_name(), "/opt/mesa/libOSMesa.so.8");
  old ? ::setenv("LOOPSCOPE_OSMESA_LIBRARY", saved.c_str(), 1)
      : ::unsetenv("LOOPSCOPE_OSMESA_LIBRARY");
}

}  // namespace
}  // namespace loopscope
