// The writer of the version 2 I mesh section (docs/bitstream.md, "Version 2: I mesh section") and the
// vertex order it codes in: the order in which its traversal first meets each vertex.
#pragma once

#include <cstdint>
#include <vector>

#include "enc/section_writer.h"

namespace famc {

// The coded order of the version 2 I mesh for these triangles (vertex indices below V): entry c is the
// index of the vertex the traversal meets c-th; the vertices of no triangle last, in increasing index.
// The traversal depends on the triangles' order and windings, not on the vertex indices, so the
// triangles relabelled by this order (same list order) traverse to the identity.
std::vector<uint32_t> imesh_v2_vertex_order(uint32_t V, const std::vector<Triangle>& triangles);

// The version 2 I mesh section of `s`. Preconditions: s.positions on the grid of h (h.num_vertices of
// them, coded order); s.triangles (h.num_triangles, coded indices) are in traversal order, i.e.
// imesh_v2_vertex_order(V, s.triangles) is the identity (else std::invalid_argument); with
// s.vertex_order_present, s.coded_to_original is a permutation of 0..V-1. The decoder outputs the
// same triangles with the same windings, in traversal order and each starting at a corner of its own.
std::vector<uint8_t> write_imesh_section_v2(const StreamHeader& h, const ImeshSyntax& s, SectionBits& bits);

}  // namespace famc
