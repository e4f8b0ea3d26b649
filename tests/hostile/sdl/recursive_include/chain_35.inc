#include "chain_36.inc"
