// The CLI's help texts, kept in one place so `--help` and the README say the same.
#include <cstdio>

#include "commands.h"

namespace primseg::cli {

void printMainHelp() {
  std::printf(
      "primseg %s - find the planes, cylinders, spheres and cones of a triangle mesh\n"
      "(hierarchical primitive clustering of mesh faces)\n"
      "\n"
      "Usage:\n"
      "  primseg segment INPUT [options]   cluster INPUT into primitives, print a summary,\n"
      "                                    write the JSON result and/or a coloured PLY\n"
      "  primseg info INPUT                faces, vertices, components, bounding box, repairs\n"
      "  primseg eval INPUT --truth LABELS.yml [...]\n"
      "                                    segment and score against ground-truth labels\n"
      "  primseg --help | --version\n"
      "\n"
      "INPUT is a binary or ASCII .stl, an .obj or an .off file.\n"
      "'primseg COMMAND --help' describes the options of a command.\n"
      "\n"
      "Exit status: 0 success, 1 bad input (unreadable or malformed file, output not\n"
      "written), 2 bad usage (unknown option, missing or invalid value), 130 interrupted.\n",
      PRIMSEG_VERSION);
}

void printSegmentHelp() {
  std::printf(
      "Usage: primseg segment INPUT [--clusters K | --max-error E] [options]\n"
      "\n"
      "Stop rule (default: automatic, the natural cluster count of the part):\n"
      "  --clusters K          stop at K clusters (K a positive integer; see the note)\n"
      "  --max-error E         merge while every cluster's RMS distance to its primitive\n"
      "                        stays <= E x bounding-box diagonal (E > 0, e.g. 0.001)\n"
      "Model:\n"
      "  --types LIST          primitive types allowed, comma-separated from\n"
      "                        plane,cylinder,sphere,cone (or all; default all)\n"
      "  --no-smoothness       leave out the boundary-smoothness term of the merge cost\n"
      "  --no-refine           skip the boundary clean-up pass after the cut\n"
      "  --weld-tolerance T    also weld vertices closer than T x diagonal (default 0:\n"
      "                        identical positions only)\n"
      "Output:\n"
      "  --json OUT.json       write the result as JSON ('-' = stdout; the summary then\n"
      "                        goes to stderr)\n"
      "  --ply OUT.ply         write the mesh with one colour per cluster (binary PLY)\n"
      "\n"
      "Output files are written atomically (OUT.tmp, then renamed) and never over INPUT.\n"
      "The summary (clusters per type, residuals, seconds) goes to stdout; on a terminal a\n"
      "progress line is drawn on stderr, and Ctrl-C cancels cleanly (exit 130).\n"
      "Notes: the clustering never merges faces of different connected components, so\n"
      "at least one cluster per component remains.\n");
}

void printInfoHelp() {
  std::printf(
      "Usage: primseg info INPUT [--weld-tolerance T]\n"
      "\n"
      "Prints the face, vertex and component counts, the bounding box and what building\n"
      "the mesh repaired or found (welded, unused vertices; degenerate, duplicate, flipped\n"
      "faces; non-manifold and boundary edges).\n");
}

}  // namespace primseg::cli
