<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:14">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="2" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="5" auto="false" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.05" comment="Initial inter-particle distance" units_comment="metres (m)">
                <pointmin x="4" y="0.5" z="-0.1" />
                <pointmax x="6" y="9.5" z="7.5" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setmkbound mk="5" />
                    <drawbox>
                        <boxfill>bottom | left | right | front | back</boxfill>
                        <point x="0.0" y="0.0" z="0.0" />
                        <size x="10.0" y="10.0" z="7.0" />
                    </drawbox>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawcylinder radius="0.05" mask="1">
                        <point x="5" y="5" z="5" />
                        <point x="5" y="6" z="5" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.05" mask="1">
                        <point x="5" y="6" z="5" />
                        <point x="5" y="7" z="5" />
                    </drawcylinder>
                    <setmkbound mk="2" />
                    <drawcylinder radius="0.05" mask="1">
                        <point x="5" y="7" z="5" />
                        <point x="5" y="8" z="5" />
                    </drawcylinder>
                    <setmkbound mk="3" />
                    <drawcylinder radius="0.05" mask="1">
                        <point x="5" y="8" z="5" />
                        <point x="5" y="9" z="5" />
                    </drawcylinder>
                    <shapeout file="" reset="true" />
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="0-3" relativeweight="1.0" property="steel" />
        </floatings>
        <properties>
            <propertyfile file="Floating_Materials.xml" path="materials" />
        </properties>
    </casedef>
    <execution>
        <special>
            <chrono>
                <_savedata value="0.02" comment="Saves CSV with data exchange for each time interval (0=all steps)" />
                <schemescale value="1" comment="Scale used to create the initial scheme of Chrono objects (default=1)" />
                <bodyfloating id="arm" mkbound="0-3" />
                <link_spheric idbody1="arm0">
                    <rotpoint x="5" y="5" z="5" comment="Point for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_spheric>
                <link_spheric idbody1="arm0" idbody2="arm1">
                    <rotpoint x="5" y="6" z="5" comment="Point for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_spheric>
                <link_spheric idbody1="arm1" idbody2="arm2">
                    <rotpoint x="5" y="7" z="5" comment="Point for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_spheric>
                <link_spheric idbody1="arm2" idbody2="arm3">
                    <rotpoint x="5" y="8" z="5" comment="Point for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_spheric>
            </chrono>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="1" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="0" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="0" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="6" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
        <particles np="7852" nb="7852" nbf="7200" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="4" y="0.5" z="0" />
                    <posmax x="5.95" y="9.45" z="5.05" />
                </positions>
                <fixed count="7200" id="0-7199" mkcount="1" mkvalues="15" />
                <floating count="652" id="7200-7851" mkcount="4" mkvalues="10-13" />
            </_summary>
            <fixed mkbound="5" mk="15" begin="0" count="7200" />
            <floating mkbound="0" mk="10" begin="7200" count="161" property="steel">
                <massbody value="20.125" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="5" y="5.47826" z="5" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="1.73424" v12="2.51535e-17" v13="0" />
                    <values v21="2.51535e-17" v22="0.075" v23="0" />
                    <values v31="0" v32="0" v33="1.73424" />
                </inertia>
            </floating>
            <floating mkbound="1" mk="11" begin="7361" count="161" property="steel">
                <massbody value="20.125" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="5" y="6.47826" z="5" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="1.73424" v12="2.51535e-17" v13="0" />
                    <values v21="2.51535e-17" v22="0.075" v23="-8.67362e-19" />
                    <values v31="0" v32="-8.67362e-19" v33="1.73424" />
                </inertia>
            </floating>
            <floating mkbound="2" mk="12" begin="7522" count="161" property="steel">
                <massbody value="20.125" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="5" y="7.47826" z="5" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="1.73424" v12="3.90313e-17" v13="0" />
                    <values v21="3.90313e-17" v22="0.075" v23="3.03577e-18" />
                    <values v31="0" v32="3.03577e-18" v33="1.73424" />
                </inertia>
            </floating>
            <floating mkbound="3" mk="13" begin="7683" count="169" property="steel">
                <massbody value="21.125" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="5" y="8.50296" z="5" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="1.99544" v12="-6.67869e-17" v13="0" />
                    <values v21="-6.67869e-17" v22="0.07875" v23="3.03577e-18" />
                    <values v31="0" v32="3.03577e-18" v33="1.99544" />
                </inertia>
            </floating>
            <properties>
                <links>
                    <link mk="10-13" property="steel" />
                </links>
                <property name="steel">
                    <Young_Modulus value="210000000000.0" comment="Young Modulus (N/m2)" />
                    <PoissonRatio value="0.30" comment="Poisson Ratio (-)" />
                    <Restitution_Coefficient value="0.80" comment="Restitution Coefficient (-)" />
                    <Kfric value="0.45" comment="Kinetic friction coefficient" />
                </property>
            </properties>
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.05" units_comment="metres (m)" />
            <h value="0.086602540378" units_comment="metres (m)" />
            <b value="1428571.4286" units_comment="Pascal (Pa)" />
            <massbound value="0.125" units_comment="kg" />
            <massfluid value="0.125" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CasePendulum__Actual.vtk" mk="10-13,15" mkbound="0-3,5" />
        </vtkout>
    </execution>
</case>
