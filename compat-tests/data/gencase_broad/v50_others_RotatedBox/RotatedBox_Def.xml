<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase4 v4.0.068 (27-04-2018)" date="07-05-2018 12:03:12">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="15" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="3" />
        <geometry>
            <definition dp="0.005" units_comment="metres (m)">
                <pointmin x="-0.2" y="-0.2" z="-0.2" />
                <pointmax x="3" y="0.7" z="0.3" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <!-- Fluid -->
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="0.25" y="0.5" z="0.1" />
                    </drawbox>
                    <!-- Rotated box -->
                    <setmkbound mk="2" />
                    <rotateline ang="40">
                        <point x="0.45" y="0.145" z="0" />
                        <point x="0.45" y="0.145" z="1" />
                    </rotateline>
                    <drawbox>
                        <boxfill>all ^ top ^ bottom</boxfill>
                        <point x="0.45" y="0.04" z="0" />
                        <size x="0.05" y="0.21" z="0.04" />
                    </drawbox>
                    <matrixreset />
                    <!-- Not rotated box -->
                    <setmkbound mk="3" />
                    <drawbox>
                        <boxfill>all ^ top ^ bottom</boxfill>
                        <point x="0.45" y="0.25" z="0" />
                        <size x="0.05" y="0.21" z="0.04" />
                    </drawbox>
                    <!-- Walls -->
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>left | front | back</boxfill>
                        <point x="0" y="0.0" z="0" />
                        <size x="0.8" y="0.5" z="0.15" />
                    </drawbox>
                    <!-- Floor -->
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>bottom</boxfill>
                        <point x="0" y="0.0" z="0" />
                        <size x="0.8" y="0.5" z="0.15" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
        <initials>
            <_move mkfluid="0" x="0" y="0" z="0.0025" />
            <rotateaxis mkbound="3" angle="-40" anglesunits="degrees">
                <axisp1 x="0.45" y="0.355" z="0" />
                <axisp2 x="0.45" y="0.355" z="1" />
            </rotateaxis>
        </initials>
    </casedef>
    <execution>
        <parameters>
            <parameter key="PosDouble" value="0" comment="Precision in particle interaction 0:Simple, 1:Double, 2:Uses and saves double (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (def=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Eulerian equations (def=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (def=1)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity Formulation 1:Artificial, 2:Laminar+SPS (def=1)" />
            <parameter key="Visco" value="0.05" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="0" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="0" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
			<parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (def=0)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="1.2" comment="Time of simulation" />
            <parameter key="TimeOut" value="0.01" comment="Time between output files" />
            <parameter key="PartsOutMax" value="1" comment="%/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimun and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="129683" nb="30683" nbf="30683" mkboundfirst="4" mkfluidfirst="1">
            <_summary>
                <fixed count="30683" id="0-30682" mkcount="4" mkvalues="4-7" />
                <fluid count="99000" id="30683-129682" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="0" mk="4" begin="0" count="12630" />
            <fixed mkbound="1" mk="5" begin="12630" count="16261" />
            <fixed mkbound="2" mk="6" begin="28891" count="960" />
            <fixed mkbound="3" mk="7" begin="29851" count="832" />
            <fluid mkfluid="0" mk="1" begin="30683" count="99000" />
        </particles>
        <constants>
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.005" units_comment="metres (m)" />
            <h value="8.6602540378E-03" units_comment="metres (m)" />
            <b value="2.9955535714E+04" units_comment="Pascal (Pa)" />
            <massbound value="1.2500000000E-04" units_comment="kg" />
            <massfluid value="1.2500000000E-04" units_comment="kg" />
        </constants>
        <motion />
    </execution>
</case>
