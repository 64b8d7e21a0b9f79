<!-- expect: nests its elements more than 64 deep -->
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
  <ParameterList name="Boundary Conditions">
    <ParameterList name="left">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.0, 0.002, 0.02}"/>
      <Parameter name="Dofs" type="string" value="u v psi"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Loads">
    <ParameterList name="pull">
      <Parameter name="Node IDs" type="Array(int)" value="{28, 131}"/>
      <Parameter name="Total Force" type="Array(double)" value="{1.0e3, 0.0, 0.0}"/>
      <ParameterList name="Time Function">
        <Parameter name="Type" type="string" value="Table"/>
        <Parameter name="Times" type="Array(double)" value="{0.0, 1.0e-5, 2.0e-5}"/>
        <Parameter name="Values" type="Array(double)" value="{0.0, 1.0, 0.0}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Initial Conditions">
    <ParameterList name="spin">
      <Parameter name="Node IDs" type="Array(int)" value="{115}"/>
      <Parameter name="Velocity" type="Array(double)" value="{0.0, 5.0, 0.0}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integrator">
    <Parameter name="Type" type="string" value="Central Difference"/>
    <Parameter name="Time Step" type="double" value="1.0e-7"/>
    <Parameter name="Final Time" type="double" value="1.0e-5"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="results/nested_lists"/>
    <Parameter name="Interval" type="int" value="10"/>
    <ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"><ParameterList name="a"></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList>
    <Parameter name="Tracked Nodes" type="Array(int)" value="{115, 184}"/>
  </ParameterList>
</ParameterList>
