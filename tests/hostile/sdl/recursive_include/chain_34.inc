#include "chain_35.inc"
