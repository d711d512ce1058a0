# render/: reads a run's logs and draws them (OSMesa), encodes clips (FFmpeg), plots
# them (gnuplot) and writes the HTML report. It never links into sim/.
add_library(mixsim_render STATIC
  run_log.cc
  hud_font.cc
  scene_renderer.cc
  road_mesh.cc
  track.cc
  video_encoder.cc
  clip.cc
  gnuplot.cc
  plots.cc
  sweep_plots.cc
  html_report.cc
  png_image.cc
)
target_include_directories(mixsim_render PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(mixsim_render PRIVATE GL_GLEXT_PROTOTYPES
  MIXSIM_FONT_FILE="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
target_link_libraries(mixsim_render PUBLIC mixsim_common PkgConfig::OSMESA PkgConfig::AV ${STB_LIBRARY})
add_library(mixsim::render ALIAS mixsim_render)
