// The text of stages/report/figures.py, compiled into the program (figures_script.cpp is generated
// from it by CMake), so report.figures needs no file beside the executable.
#pragma once

namespace aff {
extern const char* const kFiguresScript;
}
