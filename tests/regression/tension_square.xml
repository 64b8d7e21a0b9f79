<!--
  Regression deck: inputs/tension_square.xml reduced (10 mm cells instead of 5 mm, about 100
  cells; dt 2e-7 s; to 400 microseconds). Its key numbers are in tension_square.ref.
-->
<ParameterList name="fracsim">
  <ParameterList name="Geometry">
    <Parameter name="Type" type="string" value="Voronoi"/>
    <Parameter name="Thickness" type="double" value="0.1"/>
    <ParameterList name="Voronoi">
      <Parameter name="Domain" type="Array(double)" value="{0.0, 0.0, 0.1, 0.1}"/>
      <Parameter name="Cell Size" type="double" value="0.01"/>
      <Parameter name="Seed" type="int" value="1"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Material">
    <Parameter name="Young's Modulus" type="double" value="3.0e10"/>
    <Parameter name="Shear Modulus" type="double" value="1.25e10"/>
    <Parameter name="Density" type="double" value="2400.0"/>
  </ParameterList>
  <ParameterList name="Fracture">
    <Parameter name="Enabled" type="bool" value="true"/>
    <Parameter name="Critical Strain Mean" type="double" value="1.0e-4"/>
    <Parameter name="Critical Strain Std Dev" type="double" value="2.0e-5"/>
    <Parameter name="Critical Rotation Mean" type="double" value="1.0e-3"/>
    <Parameter name="Critical Rotation Std Dev" type="double" value="2.0e-4"/>
    <Parameter name="Seed" type="int" value="1"/>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="bottom">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.0, 0.1, 0.008}"/>
      <Parameter name="Dofs" type="string" value="v"/>
    </ParameterList>
    <ParameterList name="bottom left corner">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.0, 0.02, 0.008}"/>
      <Parameter name="Dofs" type="string" value="u"/>
    </ParameterList>
    <ParameterList name="pull">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.092, 0.1, 0.1}"/>
      <Parameter name="Dofs" type="string" value="v"/>
      <Parameter name="Displacement" type="double" value="2.5e-5"/>
      <ParameterList name="Time Function">
        <Parameter name="Type" type="string" value="Ramp"/>
        <Parameter name="Duration" type="double" value="5.0e-4"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integrator">
    <Parameter name="Type" type="string" value="Central Difference"/>
    <Parameter name="Time Step" type="double" value="2.0e-7"/>
    <Parameter name="Final Time" type="double" value="4.0e-4"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="results/tension_square"/>
    <Parameter name="Interval" type="int" value="50"/>
    <Parameter name="Tracked Points" type="Array(double)" value="{0.05, 0.1}"/>
    <ParameterList name="Force Displacement">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.092, 0.1, 0.1}"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
