<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:34:43">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.1" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.025" units_comment="metres (m)">
                <pointmin x="2.8" y="0" z="-0.1" />
                <pointmax x="25" y="0" z="2.6" />
            </definition>
            <commands>
                <list name="Element" printcall="false">
                    <drawfilestl file="Segment.stl">
                        <drawscale x="0.001" y="0.001" z="0.001" />
                        <drawmove x="2" y="1" z="0.7" />
                    </drawfilestl>
                    <fillbox x="6.5" y="0" z="1.5">
                        <modefill>void</modefill>
                        <point x="-1" y="-1" z="0" />
                        <size x="20" y="2" z="1.9" />
                    </fillbox>
                    <move x="1.3" y="0" z="0" />
                </list>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <!-- Wavemaker -->
                    <setmkbound mk="10" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="2.96" y="-1" z="0" />
                        <size x="0.03" y="2" z="2.5" />
                    </drawbox>
                    <!-- Beach boundary -->
                    <setmkbound mk="11" />
                    <drawprism mask="5|6">
                        <point x="30" y="-1" z="3" />
                        <point x="10" y="-1" z="0" />
                        <point x="0" y="-1" z="0" />
                        <point x="0" y="-1" z="3" />
                        <point x="30" y="1" z="3" />
                        <point x="10" y="1" z="0" />
                        <point x="0" y="1" z="0" />
                        <point x="0" y="1" z="3" />
                    </drawprism>
                    <!-- First element -->
                    <setmkbound mk="0" />
                    <runlist name="Element" />
                    <!-- Second element -->
                    <setmkbound mk="1" />
                    <runlist name="Element" />
                    <!-- Third element -->
                    <setmkbound mk="2" />
                    <runlist name="Element" />
                    <!-- Fourth element -->
                    <setmkbound mk="3" />
                    <runlist name="Element" />
                    <!-- Fifth element -->
                    <!-- <setmkbound mk="4" /> -->
                    <!-- <runlist name="Element" /> -->
                    <!-- Fluid -->
                    <matrixreset />
                    <setmkfluid mk="0" />
                    <fillbox x="4" y="0" z="0.5">
                        <modefill>void</modefill>
                        <point x="-1" y="-3" z="0" />
                        <size x="30" y="6" z="1.5" />
                    </fillbox>
                    <_pointsmkout file="fluid" />
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="0-3" relativeweight="0.5" />
        </floatings>
        <motion>
            <objreal ref="10">
                <!-- No movement is pre-assigned to the piston -->
                <begin mov="1" start="0" />
                <mvnull id="1" />
            </objreal>
        </motion>
    </casedef>
    <execution>
        <special>
            <chrono>
                <_savedata value="0.02" comment="Saves CSV with data exchange for each time interval (0=all steps)" />
                <schemescale value="1" comment="Scale used to create the initial scheme of Chrono objects (default=1)" />
                <bodyfloating id="arm" mkbound="0-3" />
                <link_pointline idbody1="arm0">
                    <slidingvector x="0" y="0" z="1" comment="Sliding vector direction" />
                    <rotpoint x="5.8" y="0" z="1.5" comment="Sliding point in the body" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_pointline>
                <link_hinge idbody1="arm0" idbody2="arm1">
                    <rotpoint x="7.15" y="0" z="1.5" comment="Point for rotation" />
                    <rotvector x="0" y="1" z="0" comment="Vector direction for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_hinge>
                <link_hinge idbody1="arm1" idbody2="arm2">
                    <rotpoint x="8.45" y="0" z="1.5" comment="Point for rotation" />
                    <rotvector x="0" y="1" z="0" comment="Vector direction for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_hinge>
                <link_hinge idbody1="arm2" idbody2="arm3">
                    <rotpoint x="9.75" y="0" z="1.5" comment="Point for rotation" />
                    <rotvector x="0" y="1" z="0" comment="Vector direction for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_hinge>
            </chrono>
            <wavepaddles>
                <piston>
                    <mkbound value="10" comment="Mk-Bound of selected particles" />
                    <start value="0" comment="Start time (default=0)" />
                    <duration value="0" comment="Movement duration, Zero is the end of simulation (default=0)" />
                    <depth value="1.5" comment="Water depth (default=0)" />
                    <pistondir x="1" y="0" z="0" comment="Movement direction (default=(1,0,0))" />
                    <waveorder value="2" comment="Order wave generation 1:1st order, 2:2nd order (default=1)" />
                    <waveheight value="0.2" comment="Wave height" />
                    <waveperiod value="1.5" comment="Wave period" />
                    <gainstroke value="1" comment="Gain factor to amplify/reduce the paddle stroke (default=1)" />
                    <phase value="0" comment="Initial wave phase in function of PI (default=0)" />
                    <ramp value="0" comment="Periods of ramp (default=0)" />
                    <savemotion periods="24" periodsteps="20" xpos="2" zpos="-0.15" comment="Saves motion data. xpos and zpos are optional. zpos=-depth of the measuring point" />
                </piston>
            </wavepaddles>
        </special>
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
            <parameter key="RigidAlgorithm" value="3" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="10" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.05" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="30801" nb="3962" nbf="1037" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="2.8" y="0" z="0" />
                    <posmax x="24.95" y="0" z="2.5" />
                </positions>
                <fixed count="1037" id="0-1036" mkcount="1" mkvalues="21" />
                <moving count="300" id="1037-1336" mkcount="1" mkvalues="20" />
                <floating count="2625" id="1337-3961" mkcount="4" mkvalues="10-13" />
                <fluid count="26839" id="3962-30800" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="11" mk="21" begin="0" count="1037" />
            <moving mkbound="10" mk="20" begin="1037" count="300" refmotion="0" />
            <floating mkbound="0" mk="10" begin="1337" count="655">
                <massbody value="204.688" units_comment="kg" />
                <masspart value="0.625" units_comment="kg" />
                <center x="6.49603" y="0" z="1.50011" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="1.72676" v12="0" v13="0.0385788" />
                    <values v21="0" v22="28.9392" v23="0" />
                    <values v31="0.0385788" v32="0" v33="27.2124" />
                </inertia>
            </floating>
            <floating mkbound="1" mk="11" begin="1992" count="655">
                <massbody value="204.688" units_comment="kg" />
                <masspart value="0.625" units_comment="kg" />
                <center x="7.79603" y="0" z="1.50011" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="1.72676" v12="0" v13="0.0385788" />
                    <values v21="0" v22="28.9392" v23="0" />
                    <values v31="0.0385788" v32="0" v33="27.2124" />
                </inertia>
            </floating>
            <floating mkbound="2" mk="12" begin="2647" count="655">
                <massbody value="204.688" units_comment="kg" />
                <masspart value="0.625" units_comment="kg" />
                <center x="9.09603" y="0" z="1.50011" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="1.72676" v12="0" v13="0.0385788" />
                    <values v21="0" v22="28.9392" v23="0" />
                    <values v31="0.0385788" v32="0" v33="27.2124" />
                </inertia>
            </floating>
            <floating mkbound="3" mk="13" begin="3302" count="660">
                <massbody value="206.25" units_comment="kg" />
                <masspart value="0.625" units_comment="kg" />
                <center x="10.401" y="0" z="1.50011" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="1.72871" v12="0" v13="0.038695" />
                    <values v21="0" v22="29.6043" v23="0" />
                    <values v31="0.038695" v32="0" v33="27.8756" />
                </inertia>
            </floating>
            <fluid mkfluid="0" mk="1" begin="3962" count="26839" />
        </particles>
        <constants>
            <data2d value="true" />
            <data2dposy value="0" units_comment="metres (m)" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.025" units_comment="metres (m)" />
            <h value="0.038890872965" units_comment="metres (m)" />
            <b value="910928.57143" units_comment="Pascal (Pa)" />
            <massbound value="0.625" units_comment="kg" />
            <massfluid value="0.625" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" />
                <mvnull id="1" />
            </objreal>
        </motion>
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CasePelamis__Actual.vtk" mk="10-13,20-21" mkbound="0-3,10-11" />
        </vtkout>
    </execution>
</case>
