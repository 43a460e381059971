<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:13">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="2" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="3" auto="false" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.05" comment="Initial inter-particle distance" units_comment="metres (m)">
                <pointmin x="-4.0" y="-0.5" z="-0.5" />
                <pointmax x="12.5" y="10.5" z="7.5" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkbound mk="10" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-3.5" y="3.0" z="-0.1" />
                        <size x="14.5" y="3.5" z="0.1" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="10.9" y="3.0" z="0" />
                        <size x="0.1" y="3.5" z="4" />
                    </drawbox>
                    <setmkbound mk="53" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.8" y="5" z="0.8" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <setmkbound mk="54" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.8" y="4" z="0.8" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="53-54" relativeweight="1.2" property="soft-wood">
                <linearvelini x="6" y="0" z="6" units_comment="m/s" />
                <angularvelini x="0" y="8" z="0" units_comment="rad/s" />
            </floating>
        </floatings>
        <properties>
            <propertyfile file="Floating_Materials.xml" path="materials" />
            <links>
                <link mkbound="10" property="steel" comment="Property for the fixed bound" />
            </links>
        </properties>
    </casedef>
    <execution>
        <special>
            <chrono>
                <_savedata value="0.01" comment="Saves CSV with data exchange for each time interval (0=all steps)" />
                <schemescale value="1" comment="Scale used to create the initial scheme of Chrono objects (default=1)" />
                <collision activate="true">
                    <distancedp value="0.5" comment="Allowed collision overlap according Dp (default=0.5)" />
                    <contactmethod value="1" comment="Contact method type. 0:NSC (Non Smooth Contacts), 1:SMC (SMooth Contacts). (default=0)" />
                </collision>
                <bodyfixed id="domain" mkbound="10" modelfile="AutoActual" _modelnormal="invert" />
                <bodyfloating id="box" mkbound="53-54" modelfile="AutoActual" />
                <link_linearspring idbody1="domain" idbody2="box54">
                    <point_fb1 x="0.5" y="4.25" z="0.5" comment="Point in body 1" />
                    <point_fb2 x="1.05" y="4.25" z="1.05" comment="Point in body 2" />
                    <stiffness value="1000" comment="Stiffness [N/m]" />
                    <damping value="100" comment="Damping [Ns/m]" />
                    <rest_length value="2.5" comment="Spring equilibrium length [m]" />
                    <savevtk>
                        <nside value="16" comment="number of sections for each revolution. 0=not saved, 1=line (default=16)" />
                        <radius value="3" comment="spring radius (default=3)" />
                        <length value="4" comment="length for each revolution (default=1)" />
                    </savevtk>
                </link_linearspring>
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
            <parameter key="RigidAlgorithm" value="3" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="3.0" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="6" />
            </simulationdomain>
        </parameters>
        <particles np="81685" nb="81685" nbf="79023" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-3.5" y="3" z="-0.1" />
                    <posmax x="11" y="6.5" z="4" />
                </positions>
                <fixed count="79023" id="0-79022" mkcount="1" mkvalues="20" />
                <floating count="2662" id="79023-81684" mkcount="2" mkvalues="63-64" />
            </_summary>
            <fixed mkbound="10" mk="20" begin="0" count="79023" property="steel" />
            <floating mkbound="53" mk="63" begin="79023" count="1331" property="soft-wood">
                <massbody value="199.65" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="1.05" y="5.25" z="1.05" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="9.9825" v12="-2.66454e-16" v13="-6.66134e-17" />
                    <values v21="-2.66454e-16" v22="9.9825" v23="0" />
                    <values v31="-6.66134e-17" v32="0" v33="9.9825" />
                </inertia>
                <linearvelini x="6" y="0" z="6" units_comment="m/s" />
                <angularvelini x="0" y="8" z="0" units_comment="rad/s" />
            </floating>
            <floating mkbound="54" mk="64" begin="80354" count="1331" property="soft-wood">
                <massbody value="199.65" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="1.05" y="4.25" z="1.05" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="9.9825" v12="-4.66294e-16" v13="-6.66134e-17" />
                    <values v21="-4.66294e-16" v22="9.9825" v23="0" />
                    <values v31="-6.66134e-17" v32="0" v33="9.9825" />
                </inertia>
                <linearvelini x="6" y="0" z="6" units_comment="m/s" />
                <angularvelini x="0" y="8" z="0" units_comment="rad/s" />
            </floating>
            <properties>
                <links>
                    <link mk="20" property="steel" />
                    <link mk="63-64" property="soft-wood" />
                </links>
                <property name="soft-wood">
                    <Young_Modulus value="70000000.0" comment="Young Modulus (N/m2)" />
                    <PoissonRatio value="0.10" comment="Poisson Ratio (-)" />
                    <Restitution_Coefficient value="0.50" comment="Restitution Coefficient (-)" />
                    <Kfric value="0.75" comment="Kinetic friction coefficient" />
                </property>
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
            <b value="514285.71429" units_comment="Pascal (Pa)" />
            <massbound value="0.125" units_comment="kg" />
            <massfluid value="0.125" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseInitialMotionSMC__Actual.vtk" mk="20,63-64" mkbound="10,53-54" />
        </vtkout>
    </execution>
</case>
