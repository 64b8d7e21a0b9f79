<!--
  Large-rotation cantilever (Mattiasson's elastica benchmark), quasi-static.

  What it models: a slender steel-like beam, 1 m long, 0.01 m deep and 1 m thick, made of a chain
  of 40 Reissner links (File geometry: cantilever_nodes.csv, cantilever_links.csv), clamped at
  x = 0 and loaded at its tip by a dead force P perpendicular to the undeformed axis.
  Material: E = 200 GPa, G = E / 2.6; EI = E t h^3 / 12 = 16 666.7 N m^2.
  Load: P = 10 EI / L^2 = 166 666.7 N, applied in 10 load steps (a ramp over the pseudo-time 1 s).
  Expected: the tip moves to u/L = -0.5550, v/L = 0.8106 and turns by 1.4303 rad (the elastica,
  Mattiasson 1981); force_displacement.csv gives the load-deflection curve of the tip.
  energy.csv: stored energy and the external work of the load; their difference is the error of
  the trapezoidal rule on the work over 10 load steps (1.5 % here).
-->
<ParameterList name="fracsim">
  <ParameterList name="Geometry">
    <Parameter name="Type" type="string" value="File"/>
    <Parameter name="Thickness" type="double" value="1.0"/>
    <ParameterList name="File">
      <Parameter name="Nodes" type="string" value="cantilever_nodes.csv"/>
      <Parameter name="Links" type="string" value="cantilever_links.csv"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Material">
    <Parameter name="Young's Modulus" type="double" value="2.0e11"/>
    <Parameter name="Shear Modulus" type="double" value="7.6923076923076923e10"/>
    <Parameter name="Density" type="double" value="7800.0"/>
  </ParameterList>
  <ParameterList name="Fracture">
    <Parameter name="Enabled" type="bool" value="false"/>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="clamp">
      <Parameter name="Node IDs" type="Array(int)" value="{0}"/>
      <Parameter name="Dofs" type="string" value="u v psi"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Loads">
    <ParameterList name="tip">
      <Parameter name="Node IDs" type="Array(int)" value="{40}"/>
      <Parameter name="Total Force" type="Array(double)" value="{0.0, 166666.66666666667, 0.0}"/>
      <ParameterList name="Time Function">
        <Parameter name="Type" type="string" value="Ramp"/>
        <Parameter name="Duration" type="double" value="1.0"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integrator">
    <Parameter name="Type" type="string" value="Static"/>
    <Parameter name="Time Step" type="double" value="0.1"/>
    <Parameter name="Final Time" type="double" value="1.0"/>
    <ParameterList name="Static">
      <Parameter name="Load Steps" type="int" value="10"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="results/cantilever"/>
    <Parameter name="Tracked Nodes" type="Array(int)" value="{40}"/>
    <ParameterList name="Force Displacement">
      <Parameter name="Node IDs" type="Array(int)" value="{40}"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
