<!--
  The notched beam of notched_beam.xml under quasi-static crack-mouth-opening control, past its
  peak and down its softening branch (docs/model.md, "Quasi-static control"): the way a
  fracture-energy test is run.

  What it models: the beam, supports, lattice (5 mm Voronoi cells, seed 1) and material of
  inputs/notched_beam.xml, loaded quasi-statically through the top cell over the notch (a
  platen 5 mm wide, so that the two halves can turn apart once the crack is through): its
  prescribed displacement (0.1 mm down at Final Time) times one load factor that each load step
  solves for, so that the CMOD (the "cmod" sensor) grows by 1 micrometre per step
  (Time Integrator/Static/Control = Sensor, Sensor = cmod:opening, to 0.12 mm in 120 steps).
  After every break the step is solved again at the same CMOD, one link at a time (event by
  event), so the load follows the softening branch instead of jumping. The run ends when the
  load (load:fy) falls below 10 % of its peak (Stop Sensor, Stop Below Peak Fraction). Newton
  converges at 1 mN (Nonlinear Absolute Tolerance): near failure the lattice is nearly a
  mechanism and the residual stalls at about 1e-7 of the load.
  Sensors as in notched_beam.xml; sensors.csv has the load factor after the time, a pseudo-time
  (the load step over the number of steps).
  Expected (measured, seed 1): the load rises linearly with the CMOD (77 kN/mm) until the first
  links break at the notch's tip at 557 N (CMOD 11 micrometres), peaks at 846 N at a CMOD of
  18 micrometres, then falls in the saw teeth of a brittle lattice (each break drops the load,
  the intact ligament takes it up again) as the crack runs up the ligament, to 69 N (8 % of
  the peak) at a CMOD of 101 micrometres, step 101, where the run ends: 39 links broken, 2
  Newton iterations per solve, about 11 s. What carries the last 8 %: the compressed zone
  under the platen, which neither link criterion (tension, relative rotation) breaks; pushed
  on, the load rises again there. scripts/plot-results results/notched_beam_cmod draws the load
  against the CMOD.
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
      <Parameter name="Region" type="Array(double)" value="{0.2175, 0.095, 0.2225, 0.1}"/>
      <Parameter name="Dofs" type="string" value="v"/>
      <Parameter name="Displacement" type="double" value="-1.0e-4"/>
          </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integrator">
    <Parameter name="Type" type="string" value="Static"/>
    <Parameter name="Final Time" type="double" value="1.0"/>
    <Parameter name="Time Step" type="double" value="0.01"/>
    <Parameter name="Nonlinear Absolute Tolerance" type="double" value="1.0e-3"/>
    <ParameterList name="Static">
      <Parameter name="Load Steps" type="int" value="120"/>
      <Parameter name="Control" type="string" value="Sensor"/>
      <Parameter name="Sensor" type="string" value="cmod:opening"/>
      <Parameter name="Sensor Final Value" type="double" value="1.2e-4"/>
      <Parameter name="Stop Sensor" type="string" value="load:fy"/>
      <Parameter name="Stop Below Peak Fraction" type="double" value="0.1"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="results/notched_beam_cmod"/>
    <Parameter name="Interval" type="int" value="500"/>
    
    <Parameter name="Snapshot Times" type="Array(double)" value="{0.15, 0.5, 0.84}"/>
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
