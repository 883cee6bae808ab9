// Mesh readers and writers. Every reader validates as it goes and throws
// IoError / FormatError / InvalidMeshError whose message starts with the file
// name and says exactly what is wrong.
#pragma once

#include "algorithms/mesh.h"

#include <string>
#include <vector>

namespace randcuts {

enum class MeshFormat { Off, Obj, Ply, Stl };

// Format from the file extension (case-insensitive); throws FormatError.
MeshFormat format_from_extension(const std::string& path);

// Reads OFF (ASCII and "OFF BINARY"), OBJ, PLY (ascii, binary little/big
// endian) and STL (ASCII and binary). Polygons are fan-triangulated in order.
// STL carries no connectivity: its vertices are welded when bit-identical.
TriangleMesh read_mesh(const std::string& path);

// Parses an in-memory file image; `name` is used in messages only.
TriangleMesh read_mesh_from_buffer(const std::string& buffer, MeshFormat format,
                                   const std::string& name);

// Per-vertex RGB colours, one per mesh vertex.
using VertexColors = std::vector<std::array<unsigned char, 3>>;
// Per-face RGB colours, one per mesh face.
using FaceColors = std::vector<std::array<unsigned char, 3>>;

// Binary little-endian PLY with optional vertex and face colours (MeshLab reads both).
void write_ply(const std::string& path, const TriangleMesh& mesh,
               const VertexColors* vertex_colors = nullptr,
               const FaceColors* face_colors = nullptr);

// ASCII OFF.
void write_off(const std::string& path, const TriangleMesh& mesh);

// Reads a whole file into memory; throws IoError naming the file.
std::string read_file(const std::string& path);

}  // namespace randcuts
