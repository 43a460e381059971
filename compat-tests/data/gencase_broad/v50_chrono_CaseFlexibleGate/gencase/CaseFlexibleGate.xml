<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:34:42">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.01" units_comment="metres (m)">
                <pointmin x="-0.1" y="0" z="-0.1" />
                <pointmax x="2.1" y="0" z="1.1" />
            </definition>
            <commands>
                <list name="GateBlock" printcall="false">
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.5" y="-0.1" z="0" />
                        <size x="0.03" y="0.2" z="0.2" />
                    </drawbox>
                    <move x="0" y="0" z="0.2" />
                    <setmknextbound next="true" />
                </list>
                <list name="GateBlockSmall" printcall="false">
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.5" y="-0.1" z="0" />
                        <size x="0.03" y="0.2" z="0.15" />
                    </drawbox>
                    <move x="0" y="0" z="0.15" />
                    <setmknextbound next="true" />
                </list>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-0.1" z="0" />
                        <size x="0.5" y="0.2" z="0.6" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-0.1" z="0" />
                        <size x="2.0" y="0.2" z="0.05" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>all^top</boxfill>
                        <point x="0" y="-0.1" z="0" />
                        <size x="2.0" y="0.2" z="1.2" />
                    </drawbox>
                    <shapeout file="Domain" />
                    <setmkbound mk="1" />
                    <move x="0" y="0" z="0.05" />
                    <runlist name="GateBlockSmall" />
                    <runlist name="GateBlock" times="4" />
                    <matrixreset />
                    <shapeout file="Gate" />
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="1-5" relativeweight="0.8" property="pvc" />
        </floatings>
        <properties>
            <propertyfile file="Floating_Materials.xml" path="materials" />
            <links>
                <link mkbound="0" property="pvc" comment="Property for the fixed bound" />
            </links>
        </properties>
    </casedef>
    <execution>
        <special>
            <chrono>
                <_savedata value="0.05" comment="Saves CSV with data exchange for each time interval (0=all steps)" />
                <schemescale value="1" comment="Scale used to create the initial scheme of Chrono objects (default=1)" />
                <bodyfixed id="domain" mkbound="0" />
                <bodyfloating id="hinged" mkbound="1-5" />
                <link_hinge idbody1="hinged1" idbody2="hinged2">
                    <rotpoint x="0.5" y="0" z="0.2" comment="Point for rotation" />
                    <rotvector x="0" y="1" z="0" comment="Vector direction for rotation" />
                    <stiffness value="750" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="50" comment="Torsional damping [Nms/rad]" />
                </link_hinge>
                <link_hinge idbody1="hinged2" idbody2="hinged3">
                    <rotpoint x="0.5" y="0" z="0.4" comment="Point for rotation" />
                    <rotvector x="0" y="1" z="0" comment="Vector direction for rotation" />
                    <stiffness value="750" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="50" comment="Torsional damping [Nms/rad]" />
                </link_hinge>
                <link_hinge idbody1="hinged3" idbody2="hinged4">
                    <rotpoint x="0.5" y="0" z="0.6" comment="Point for rotation" />
                    <rotvector x="0" y="1" z="0" comment="Vector direction for rotation" />
                    <stiffness value="750" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="50" comment="Torsional damping [Nms/rad]" />
                </link_hinge>
                <link_hinge idbody1="hinged4" idbody2="hinged5">
                    <rotpoint x="0.5" y="0" z="0.8" comment="Point for rotation" />
                    <rotvector x="0" y="1" z="0" comment="Vector direction for rotation" />
                    <stiffness value="750" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="50" comment="Torsional damping [Nms/rad]" />
                </link_hinge>
                <link_hinge idbody1="hinged5">
                    <rotpoint x="0.5" y="0" z="1.0" comment="Point for rotation" />
                    <rotvector x="0" y="1" z="0" comment="Vector direction for rotation" />
                    <stiffness value="750" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="50" comment="Torsional damping [Nms/rad]" />
                </link_hinge>
            </chrono>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.02" comment="Viscosity value" />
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
            <parameter key="TimeMax" value="2.0" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
        <particles np="4489" nb="803" nbf="419" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="0" y="0" z="0" />
                    <posmax x="2" y="0" z="1.09" />
                </positions>
                <fixed count="419" id="0-418" mkcount="1" mkvalues="10" />
                <floating count="384" id="419-802" mkcount="5" mkvalues="11-15" />
                <fluid count="3686" id="803-4488" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="419" property="pvc" />
            <floating mkbound="1" mk="11" begin="419" count="60" property="pvc">
                <massbody value="4.8" units_comment="kg" />
                <masspart value="0.1" units_comment="kg" />
                <center x="0.515" y="0" z="0.12" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.00896" v12="0" v13="-3.46945e-20" />
                    <values v21="0" v22="0.00956" v23="0" />
                    <values v31="-3.46945e-20" v32="0" v33="0.0006" />
                </inertia>
            </floating>
            <floating mkbound="2" mk="12" begin="479" count="80" property="pvc">
                <massbody value="6.4" units_comment="kg" />
                <masspart value="0.1" units_comment="kg" />
                <center x="0.515" y="0" z="0.295" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.02128" v12="0" v13="1.38778e-19" />
                    <values v21="0" v22="0.02208" v23="0" />
                    <values v31="1.38778e-19" v32="0" v33="0.0008" />
                </inertia>
            </floating>
            <floating mkbound="3" mk="13" begin="559" count="80" property="pvc">
                <massbody value="6.4" units_comment="kg" />
                <masspart value="0.1" units_comment="kg" />
                <center x="0.515" y="0" z="0.495" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.02128" v12="0" v13="-1.73472e-20" />
                    <values v21="0" v22="0.02208" v23="0" />
                    <values v31="-1.73472e-20" v32="0" v33="0.0008" />
                </inertia>
            </floating>
            <floating mkbound="4" mk="14" begin="639" count="80" property="pvc">
                <massbody value="6.4" units_comment="kg" />
                <masspart value="0.1" units_comment="kg" />
                <center x="0.515" y="0" z="0.695" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.02128" v12="0" v13="-1.73472e-20" />
                    <values v21="0" v22="0.02208" v23="0" />
                    <values v31="-1.73472e-20" v32="0" v33="0.0008" />
                </inertia>
            </floating>
            <floating mkbound="5" mk="15" begin="719" count="84" property="pvc">
                <massbody value="6.72" units_comment="kg" />
                <masspart value="0.1" units_comment="kg" />
                <center x="0.515" y="0" z="0.9" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.02464" v12="0" v13="8.67362e-20" />
                    <values v21="0" v22="0.02548" v23="0" />
                    <values v31="8.67362e-20" v32="0" v33="0.00084" />
                </inertia>
            </floating>
            <fluid mkfluid="0" mk="1" begin="803" count="3686" />
            <properties>
                <links>
                    <link mk="10-15" property="pvc" />
                </links>
                <property name="pvc">
                    <Young_Modulus value="3000000000.0" comment="Young Modulus (N/m2)" />
                    <PoissonRatio value="0.30" comment="Poisson Ratio (-)" />
                    <Restitution_Coefficient value="0.60" comment="Restitution Coefficient (-)" />
                    <Kfric value="0.45" comment="Kinetic friction coefficient" />
                </property>
            </properties>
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
            <b value="554965.71429" units_comment="Pascal (Pa)" />
            <massbound value="0.1" units_comment="kg" />
            <massfluid value="0.1" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseFlexibleGate_Domain_Actual.vtk" mk="10" mkbound="0" />
            <vtkfile name="CaseFlexibleGate_Gate_Actual.vtk" mk="11-15" mkbound="1-5" />
        </vtkout>
    </execution>
</case>
