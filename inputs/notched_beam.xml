<!--
  Three-point bending of a notched beam, the specimen of fracture-energy tests (docs/model.md,
  "Specimens of any shape"; docs/outputs.md, "Sensors").

  What it models: a plain-concrete beam 440 mm long, 100 mm deep and 100 mm thick on two
  supports 400 mm apart under its bottom face (the cells of 20 mm of the face about x = 20 mm
  and x = 420 mm, held vertically, the left ones also horizontally), with a notch 2 mm wide and
  50 mm deep at mid-span (notch-to-depth ratio 0.5), narrower than a cell. The cells of 20 mm
  of the top face above the notch are pushed down, from rest with a smooth start (constant
  acceleration for 0.5 ms, then constant speed: 0.2 mm in 4 ms), slowly next to the beam's
  first bending period (about 0.2 ms). Light Rayleigh damping calms the stress waves every
  breaking link sends out: a0 = 300 /s (about 2 % of critical at the first mode) and
  a1 = 1e-7 s (about 17 % at the cells' highest frequency, nothing at the beam's).

  Lattice: random Voronoi cells of mean size 5 mm (about 1 750 cells) clipped to the beam minus
  the notch, seed 1. Material: E = 30 GPa, G = 12.5 GPa, rho = 2400 kg/m^3; tensile failure
  strain 1e-4 (std dev 2e-5), rotation threshold 1e-3 rad (std dev 2e-4).
  Scheme: central difference at half the critical step, to 4 ms (about 14 000 steps).
  Sensors (sensors.csv, every 20 steps): "load", the force the loading platen's cells receive
  (load:fy < 0 while they push the beam down); "left support" and "right support", their
  reactions; "cmod", the crack-mouth opening between two points 1 mm above the bottom face, 6 mm
  either side of the notch's axis; "deflection", the top face's mid-point; "cracks", the broken
  links. scripts/plot-results results/notched_beam draws the load against the CMOD.
  Expected (measured, seed 1): the load rises with the CMOD to about 1.5 kN at a CMOD of
  9 micrometres; the first links break at the notch's tip at 0.57 ms, and the crack runs up
  towards the platen while the load falls, with the oscillations of a dynamic run (52 links
  broken at 4 ms, among them a few over the supports, and a CMOD of 0.2 mm). Quasi-static
  control (Time Integrator/Static) will follow the softening branch without them.
-->
<ParameterList name="fracsim">
  <ParameterList name="Geometry">
    <Parameter name="Type" type="string" value="Voronoi"/>
    <Parameter name="Thickness" type="double" value="0.1"/>
    <ParameterList name="Voronoi">
      <Parameter name="Boundary" type="Array(double)" value="{0.0, 0.0, 0.44, 0.0, 0.44, 0.1, 0.0, 0.1}"/>
      <Parameter name="Cell Size" type="double" value="0.005"/>
      <Parameter name="Seed" type="int" value="1"/>
      <ParameterList name="Holes">
        <ParameterList name="notch">
          <Parameter name="Polygon" type="Array(double)" value="{0.219, -0.01, 0.221, -0.01, 0.221, 0.05, 0.219, 0.05}"/>
        </ParameterList>
      </ParameterList>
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
  <ParameterList name="Contact">
    <Parameter name="Enabled" type="bool" value="true"/>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="left support">
      <Parameter name="Region" type="Array(double)" value="{0.01, 0.0, 0.03, 0.004}"/>
      <Parameter name="Dofs" type="string" value="u v"/>
    </ParameterList>
    <ParameterList name="right support">
      <Parameter name="Region" type="Array(double)" value="{0.41, 0.0, 0.43, 0.004}"/>
      <Parameter name="Dofs" type="string" value="v"/>
    </ParameterList>
    <ParameterList name="load">
      <Parameter name="Region" type="Array(double)" value="{0.21, 0.096, 0.23, 0.1}"/>
      <Parameter name="Dofs" type="string" value="v"/>
      <Parameter name="Displacement" type="double" value="-2.5e-4"/>
      <ParameterList name="Time Function">
        <Parameter name="Type" type="string" value="Table"/>
        <Parameter name="Times" type="Array(double)" value="{0, 5e-05, 0.0001, 0.00015, 0.0002, 0.00025, 0.0003, 0.00035, 0.0004, 0.00045, 0.0005, 0.005}"/>
        <Parameter name="Values" type="Array(double)" value="{0, 0.000526316, 0.00210526, 0.00473684, 0.00842105, 0.0131579, 0.0189474, 0.0257895, 0.0336842, 0.0426316, 0.0526316, 1}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integrator">
    <Parameter name="Type" type="string" value="Central Difference"/>
    <Parameter name="Final Time" type="double" value="4.0e-3"/>
    <Parameter name="Rayleigh Mass Coefficient" type="double" value="300.0"/>
    <Parameter name="Rayleigh Stiffness Coefficient" type="double" value="1.0e-7"/>
    <ParameterList name="Central Difference">
      <Parameter name="Time Step Fraction" type="double" value="0.5"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="results/notched_beam"/>
    <Parameter name="Interval" type="int" value="500"/>
    <Parameter name="Tracked Interval" type="int" value="20"/>
    <Parameter name="Snapshot Times" type="Array(double)" value="{6.0e-4, 1.0e-3, 4.0e-3}"/>
    <Parameter name="Picture Magnification" type="double" value="50.0"/>
    <ParameterList name="Sensors">
      <ParameterList name="load">
        <Parameter name="Type" type="string" value="Reaction"/>
        <Parameter name="Condition" type="string" value="load"/>
      </ParameterList>
      <ParameterList name="left support">
        <Parameter name="Type" type="string" value="Reaction"/>
        <Parameter name="Condition" type="string" value="left support"/>
      </ParameterList>
      <ParameterList name="right support">
        <Parameter name="Type" type="string" value="Reaction"/>
        <Parameter name="Condition" type="string" value="right support"/>
      </ParameterList>
      <ParameterList name="cmod">
        <Parameter name="Type" type="string" value="Opening"/>
        <Parameter name="Points" type="Array(double)" value="{0.214, 0.001, 0.226, 0.001}"/>
      </ParameterList>
      <ParameterList name="deflection">
        <Parameter name="Type" type="string" value="Displacement"/>
        <Parameter name="Point" type="Array(double)" value="{0.22, 0.099}"/>
      </ParameterList>
      <ParameterList name="cracks">
        <Parameter name="Type" type="string" value="Cracks"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>
