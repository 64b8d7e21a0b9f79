<!--
  Uniaxial tension of a double-edge-notched plate, the specimen of direct tension tests on
  concrete (docs/model.md, "Specimens of any shape"; docs/outputs.md, "Sensors").

  What it models: a plain-concrete plate 200 mm x 200 mm, 50 mm thick, with two notches 25 mm
  deep and 5 mm wide at mid-height, one in each side face (holes that reach beyond the
  boundary). Its bottom row of cells is clamped; its top row is held against sliding and
  turning and pulled up from rest with a smooth start (constant acceleration for 0.5 ms, then
  constant speed: 50 micrometres in 2.5 ms), under central differences at half the critical
  step, to 2 ms; light Rayleigh damping (a0 = 300 /s, a1 = 1e-7 s, as in notched_beam.xml)
  calms the stress waves.

  Lattice: random Voronoi cells of mean size 4 mm (about 2 500 cells) in the square minus the
  notches, seed 1. Material: E = 30 GPa, G = 12.5 GPa, rho = 2400 kg/m^3; tensile failure
  strain 1e-4 (std dev 2e-5), rotation threshold 1e-3 rad (std dev 2e-4).
  Sensors (sensors.csv, every 20 steps): "pull", the force on the top row (pull:fy > 0 while
  it pulls); "left cod" and "right cod", the opening of each notch between points 10 mm
  below and above it, 10 mm in from the face; "gauge", a 30 mm strain gauge in the lower half,
  away from the crack; "cracks", the broken links.
  scripts/plot-results results/den_plate draws minus the first reaction's fy against the first
  opening, the left notch's (its options x and y name any two columns, as they are written).
  Expected (measured, seed 1): the load rises linearly; the first links break at a notch's
  tip at about 0.5 ms (6.2 kN), the load peaks at about 9.2 kN at 0.7 ms while cracks grow from
  both notches, and drops once they cross the ligament (about 160 links broken at 2 ms), to the
  oscillations of the separated halves; the notches' openings grow to about 39 micrometres
  and the gauge, unloaded by the crack, returns to about zero.
-->
<ParameterList name="fracsim">
  <ParameterList name="Geometry">
    <Parameter name="Type" type="string" value="Voronoi"/>
    <Parameter name="Thickness" type="double" value="0.05"/>
    <ParameterList name="Voronoi">
      <Parameter name="Domain" type="Array(double)" value="{0.0, 0.0, 0.2, 0.2}"/>
      <Parameter name="Cell Size" type="double" value="0.004"/>
      <Parameter name="Seed" type="int" value="1"/>
      <ParameterList name="Holes">
        <ParameterList name="left notch">
          <Parameter name="Polygon" type="Array(double)" value="{-0.01, 0.0975, 0.025, 0.0975, 0.025, 0.1025, -0.01, 0.1025}"/>
        </ParameterList>
        <ParameterList name="right notch">
          <Parameter name="Polygon" type="Array(double)" value="{0.175, 0.0975, 0.21, 0.0975, 0.21, 0.1025, 0.175, 0.1025}"/>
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
    <ParameterList name="bottom">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.0, 0.2, 0.004}"/>
      <Parameter name="Dofs" type="string" value="u v psi"/>
    </ParameterList>
    <ParameterList name="top held">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.196, 0.2, 0.2}"/>
      <Parameter name="Dofs" type="string" value="u psi"/>
    </ParameterList>
    <ParameterList name="top">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.196, 0.2, 0.2}"/>
      <Parameter name="Dofs" type="string" value="v"/>
      <Parameter name="Displacement" type="double" value="5.0e-5"/>
      <ParameterList name="Time Function"> <!-- from rest: constant acceleration, then speed -->
        <Parameter name="Type" type="string" value="Table"/>
        <Parameter name="Times" type="Array(double)" value="{0, 5e-05, 0.0001, 0.00015, 0.0002, 0.00025, 0.0003, 0.00035, 0.0004, 0.00045, 0.0005, 0.0025}"/>
        <Parameter name="Values" type="Array(double)" value="{0, 0.00111111, 0.00444444, 0.01, 0.0177778, 0.0277778, 0.04, 0.0544444, 0.0711111, 0.09, 0.111111, 1}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integrator">
    <Parameter name="Type" type="string" value="Central Difference"/>
    <Parameter name="Final Time" type="double" value="2.0e-3"/>
    <Parameter name="Rayleigh Mass Coefficient" type="double" value="300.0"/>
    <Parameter name="Rayleigh Stiffness Coefficient" type="double" value="1.0e-7"/>
    <ParameterList name="Central Difference">
      <Parameter name="Time Step Fraction" type="double" value="0.5"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="results/den_plate"/>
    <Parameter name="Interval" type="int" value="500"/>
    <Parameter name="Snapshot Times" type="Array(double)" value="{1.0e-3, 2.0e-3}"/>
    <Parameter name="Tracked Interval" type="int" value="20"/>
    <Parameter name="Picture Magnification" type="double" value="50.0"/>
    <ParameterList name="Sensors">
      <ParameterList name="pull">
        <Parameter name="Type" type="string" value="Reaction"/>
        <Parameter name="Condition" type="string" value="top"/>
      </ParameterList>
      <ParameterList name="left cod">
        <Parameter name="Type" type="string" value="Opening"/>
        <Parameter name="Points" type="Array(double)" value="{0.01, 0.09, 0.01, 0.11}"/>
      </ParameterList>
      <ParameterList name="right cod">
        <Parameter name="Type" type="string" value="Opening"/>
        <Parameter name="Points" type="Array(double)" value="{0.19, 0.09, 0.19, 0.11}"/>
      </ParameterList>
      <ParameterList name="gauge">
        <Parameter name="Type" type="string" value="Opening"/>
        <Parameter name="Points" type="Array(double)" value="{0.1, 0.03, 0.1, 0.06}"/>
      </ParameterList>
      <ParameterList name="cracks">
        <Parameter name="Type" type="string" value="Cracks"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>
