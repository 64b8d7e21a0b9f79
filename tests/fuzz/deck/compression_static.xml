<!-- A Voronoi block (0.04 m x 0.02 m, 200 cells) squeezed by a prescribed top displacement of
     -4 micrometres (strain -2e-4) in 4 load steps; the bottom slides on rollers. -->
<ParameterList name="fracsim">
  <ParameterList name="Geometry">
    <Parameter name="Type" type="string" value="Voronoi"/>
    <Parameter name="Thickness" type="double" value="0.1"/>
    <ParameterList name="Voronoi">
      <Parameter name="Domain" type="Array(double)" value="{0.0, 0.0, 0.04, 0.02}"/>
      <Parameter name="Cell Size" type="double" value="0.002"/>
      <Parameter name="Seed" type="int" value="3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Material">
    <Parameter name="Young's Modulus" type="double" value="3.0e10"/>
    <Parameter name="Shear Modulus" type="double" value="1.25e10"/>
    <Parameter name="Density" type="double" value="2400.0"/>
  </ParameterList>
  <ParameterList name="Fracture">
    <Parameter name="Enabled" type="bool" value="false"/>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="bottom">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.0, 0.04, 0.0015}"/>
      <Parameter name="Dofs" type="string" value="v"/>
    </ParameterList>
    <ParameterList name="pin">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.0, 0.004, 0.0015}"/>
      <Parameter name="Dofs" type="string" value="u"/>
    </ParameterList>
    <ParameterList name="top">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.0185, 0.04, 0.02}"/>
      <Parameter name="Dofs" type="string" value="v"/>
      <Parameter name="Displacement" type="double" value="-4.0e-6"/>
      <ParameterList name="Time Function">
        <Parameter name="Type" type="string" value="Ramp"/>
        <Parameter name="Duration" type="double" value="1.0"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integrator">
    <Parameter name="Type" type="string" value="Static"/>
    <Parameter name="Time Step" type="double" value="0.25"/>
    <Parameter name="Final Time" type="double" value="1.0"/>
    <ParameterList name="Static">
      <Parameter name="Load Steps" type="int" value="4"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="results/compression"/>
    <Parameter name="Tracked Nodes" type="Array(int)" value="{100}"/>
    <ParameterList name="Force Displacement">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.0185, 0.04, 0.02}"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
