<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:24">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="3" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="15" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.2" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.002" units_comment="metres (m)">
                <pointref x="0" y="0" z="0" />
                <pointmin x="-1" y="0" z="-0.1" />
                <pointmax x="40" y="0" z="0.7" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkbound mk="10" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.002" y="-1" z="0" />
                        <size x="0.002" y="2" z="0.6" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawpoint x="-0.5" y="0" z="0.65" />
                    <drawprism mask="1|2|3|6">
                        <point x="-0.5" y="-1" z="0.6" />
                        <point x="-0.5" y="-1" z="0.0" />
                        <point x="4" y="-1" z="0" />
                        <point x="10" y="-1" z="0.6" />
                        <point x="-0.5" y="1" z="0.6" />
                        <point x="-0.5" y="1" z="0.0" />
                        <point x="4" y="1" z="0" />
                        <point x="10" y="1" z="0.6" />
                    </drawprism>
                    <setmkbound mk="50" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="2.06" y="-0.2" z="0.37" />
                        <size x="0.1" y="0.29" z="0.05" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <fillbox x="1" y="0" z="0.1">
                        <modefill>void</modefill>
                        <point x="-0.2" y="-1" z="-0.05" />
                        <size x="25.2" y="2" z="0.45" />
                    </fillbox>
                    <shapeout file="" reset="true" />
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="50" relativeweight="0.68" />
        </floatings>
        <motion>
            <objreal ref="10">
                <begin mov="1" start="0" finish="100" />
                <mvrotfile id="1" duration="100" anglesunits="degrees">
                    <file name="CaseFloatingWavesVal_Flap.dat" />
                    <axisp1 x="0" y="-1" z="0" />
                    <axisp2 x="0" y="1" z="0" />
                </mvrotfile>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="0" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="2" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="15" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.05" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="602920" nb="8078" nbf="6152" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-0.5" y="0" z="0" />
                    <posmax x="10" y="0" z="0.65" />
                </positions>
                <fixed count="6152" id="0-6151" mkcount="1" mkvalues="10" />
                <moving count="600" id="6152-6751" mkcount="1" mkvalues="20" />
                <floating count="1326" id="6752-8077" mkcount="1" mkvalues="60" />
                <fluid count="594842" id="8078-602919" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="6152" />
            <moving mkbound="10" mk="20" begin="6152" count="600" refmotion="0" />
            <floating mkbound="50" mk="60" begin="6752" count="1326">
                <massbody value="3.60672" units_comment="kg" />
                <masspart value="0.004" units_comment="kg" />
                <center x="2.11" y="0" z="0.395" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000811512" v12="0" v13="1.06165e-20" />
                    <values v21="0" v22="0.00393734" v23="0" />
                    <values v31="1.06165e-20" v32="0" v33="0.00312582" />
                </inertia>
            </floating>
            <fluid mkfluid="0" mk="1" begin="8078" count="594842" />
        </particles>
        <constants>
            <data2d value="true" />
            <data2dposy value="0" units_comment="metres (m)" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.002" units_comment="metres (m)" />
            <h value="0.0033941125497" units_comment="metres (m)" />
            <b value="124867.28571" units_comment="Pascal (Pa)" />
            <massbound value="0.004" units_comment="kg" />
            <massfluid value="0.004" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" finish="100" />
                <mvrotfile id="1" duration="100" anglesunits="degrees">
                    <file name="CaseFloatingWavesVal_Flap.dat" />
                    <axisp1 x="0" y="-1" z="0" />
                    <axisp2 x="0" y="1" z="0" />
                </mvrotfile>
            </objreal>
        </motion>
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseFloatingWavesVal__Actual.vtk" mk="10,20,60" mkbound="0,10,50" />
        </vtkout>
    </execution>
</case>
