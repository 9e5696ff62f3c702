#pragma once
/// \file
/// MS_UI_TEXT(context, text) marks a string of a core table that the window shows (a
/// criterion's long name, an algorithm's label, a setting's label) for Qt's lupdate, which the
/// build runs with -tr-function-alias QT_TRANSLATE_NOOP+=MS_UI_TEXT over the files that have
/// them (ui/CMakeLists.txt lists them); the window translates the text in that context. The
/// core itself sees the text alone and has no Qt.

#define MS_UI_TEXT(context, text) text
