# A policy (actor + its encoder) published by the learner, latched.
Header header          # stamp: when the policy was exported
uint64 version         # increases by one with every publication of a run
uint64 updates         # SAC updates behind this policy
string format          # serialisation format and version, e.g. "coder-policy-1"
uint8[] data           # the exported policy file, as written by the learning library
