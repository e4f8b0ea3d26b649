// mirror_depth_7: the lecture's mirror-and-object depth series at max_trace_level 7
// (see mirror_depth.inc).
#declare Depth = 7;
#include "mirror_depth.inc"
