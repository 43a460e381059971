<?xml version="1.0" encoding="UTF-8" ?>
<!-- Case name: sloshing -->
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:07">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0.4" auto="false" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
            <h value="0" auto="true" units_comment="metres (m)" />
            <b value="0" auto="true" units_comment="metres (m)" />
            <massbound value="0" auto="true" units_comment="kg" />
            <massfluid value="0" auto="true" units_comment="kg" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.01" comment="Initial inter-particle distance" units_comment="metres (m)">
                <pointmin x="-2" y="0" z="-1" />
                <pointmax x="2" y="0" z="2" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>dp | bound</setshapemode>
                    <setmkbound mk="0" />
                    <drawbox objname="Tank">
                        <boxfill>all</boxfill>
                        <point x="-0.7" y="-0.1" z="0" />
                        <size x="1.4" y="0.2" z="0.9" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-0.1" z="0.35" />
                        <size x="0.2" y="0.2" z="0.1" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <fillbox x="0" y="0" z="0.1">
                        <modefill>void</modefill>
                        <point x="-2" y="-0.1" z="-1" />
                        <size x="4" y="0.2" z="1.4" />
                    </fillbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" />
                <mvrectsinu id="1" duration="100">
                    <freq x="0.5" y="0.0" z="0.0" />
                    <ampl x="0.07" y="0.0" z="0.0" />
                    <phase x="0.0" y="0.0" z="0.0" />
                </mvrectsinu>
            </objreal>
        </motion>
        <floatings>
            <floating mkbound="1" relativeweight="0.5">
                <translationDOF x="0" y="1" z="1" comment="Use 0 to restrict Degrees Of Freedon for translation (default=(1,1,1))" />
                <rotationDOF x="1" y="1" z="1" comment="Use 0 to restrict Degrees Of Freedon for rotation (default=(1,1,1))" />
            </floating>
        </floatings>
    </casedef>
    <execution>
        <special />
        <parameters>
            <parameter key="PosDouble" value="0" comment="**DEPRECATED** Precision in particle interaction 0:Simple, 1:Double, 2:Uses and saves double (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.05" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="1" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="1" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="4" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1.0" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="-2" y="-0.1" z="-0.1" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="2" y="0.1" z="1" />
            </simulationdomain>
        </parameters>
        <particles np="5976" nb="631" nbf="0" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-0.7" y="0" z="0" />
                    <posmax x="0.7" y="0" z="0.9" />
                </positions>
                <moving count="460" id="0-459" mkcount="1" mkvalues="10" />
                <floating count="171" id="460-630" mkcount="1" mkvalues="11" />
                <fluid count="5345" id="631-5975" mkcount="1" mkvalues="1" />
            </_summary>
            <moving mkbound="0" mk="10" begin="0" count="460" refmotion="0" />
            <floating mkbound="1" mk="11" begin="460" count="171">
                <massbody value="8.55" units_comment="kg" />
                <masspart value="0.1" units_comment="kg" />
                <center x="0.1" y="0" z="0.4" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0057" v12="0" v13="6.50521e-20" />
                    <values v21="0" v22="0.03135" v23="0" />
                    <values v31="6.50521e-20" v32="0" v33="0.02565" />
                </inertia>
                <translationDOF x="0" y="1" z="1" comment="Use 0 to restrict Degrees Of Freedom for translation (default=(1,1,1))" />
            </floating>
            <fluid mkfluid="0" mk="1" begin="631" count="5345" />
        </particles>
        <constants>
            <data2d value="true" />
            <data2dposy value="0" units_comment="metres (m)" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.01" units_comment="metres (m)" />
            <h value="0.014142135624" units_comment="metres (m)" />
            <b value="224228.57143" units_comment="Pascal (Pa)" />
            <massbound value="0.1" units_comment="kg" />
            <massfluid value="0.1" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" />
                <mvrectsinu id="1" duration="100" anglesunits="degrees">
                    <freq x="0.5" y="0" z="0" units_comment="1/s" />
                    <ampl x="0.07" y="0" z="0" units_comment="metres (m)" />
                    <phase x="0" y="0" z="0" units_comment="degrees" />
                </mvrectsinu>
            </objreal>
        </motion>
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="FtSloshing_x0__Dp.vtk" mk="10-11" mkbound="0-1" />
        </vtkout>
    </execution>
</case>
