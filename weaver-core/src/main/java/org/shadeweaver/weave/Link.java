package org.shadeweaver.weave;

import org.shadeweaver.atoms.Port;
import org.shadeweaver.program.LinkSource;

/** How one input of a node is fed while weaving: the value it reads and why that one. */
record Link(Port param, Value value, LinkSource source) {}
