// Internal to xml/: the two dialect readers. Both fill the same Scene IR.
#pragma once

#include "xml/reader_context.h"

namespace orrery::xml {

// Each reads a whole file's root element. `parent` is -1 for the scene itself, or the group
// that includes the file (<group file="...">): its top-level groups become that group's
// children, and its window, camera and lights are ignored with a note.
void read_world(ReaderContext& r, const XMLElement* world, int parent);     // world_reader.cpp
void read_scene2017(ReaderContext& r, const XMLElement* scene, int parent); // scene2017_reader.cpp
// <window> and <camera>, as the <world> dialect writes them (world_reader.cpp).
void read_window(ReaderContext& r, const XMLElement* e);
void read_camera(ReaderContext& r, const XMLElement* camera);
// Our extension <skybox>, straight in the root element of either dialect (world_reader.cpp).
void read_skybox(ReaderContext& r, const XMLElement* e);
// One <group> element under `parent`, in each dialect.
void read_world_group(ReaderContext& r, const XMLElement* group, int parent);
void read_scene2017_group(ReaderContext& r, const XMLElement* group, int parent);

} // namespace orrery::xml
