#include "chain_38.inc"
