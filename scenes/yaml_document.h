// yaml_document: turns YAML text into a Document tree (scenes/document.h).
//
// yaml_document.cpp is the one file in the repository that includes
// yaml-cpp; everything else in scenes/ reads the Node tree. Syntax errors,
// duplicate keys, multiple documents and files with no content are reported
// as diagnostics with 1-based line:col.
#pragma once

#include <string>

#include "scenes/diagnostic.h"
#include "scenes/document.h"

namespace vine::scenes {

// Reads and parses a file (text checks of text_file.h first).
LoadResult<Node> parseYamlFile(const std::string& path);

// Parses text already in memory; `name` is the file name used in marks.
LoadResult<Node> parseYamlText(const std::string& name, const std::string& text);

// Writes a tree back as YAML text (block maps, scalar lists in flow style;
// scalars as their source text, quoted ones double-quoted), so that
// parseYamlText reads the same tree back. Comments are not kept.
std::string emitYaml(const Node& root);

}  // namespace vine::scenes
