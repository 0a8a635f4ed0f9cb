// Internal to xml/: the two dialect readers. Both fill the same Scene IR.
#pragma once

#include "xml/reader_context.h"

namespace orrery::xml {

void read_world(ReaderContext& r, const XMLElement* world);     // world_reader.cpp
void read_scene2017(ReaderContext& r, const XMLElement* scene); // scene2017_reader.cpp

} // namespace orrery::xml
