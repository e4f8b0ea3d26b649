#include "chain_31.inc"
