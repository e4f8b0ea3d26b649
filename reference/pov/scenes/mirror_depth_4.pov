// mirror_depth_4: the lecture's mirror-and-object depth series at max_trace_level 4
// (see mirror_depth.inc).
#declare Depth = 4;
#include "mirror_depth.inc"
