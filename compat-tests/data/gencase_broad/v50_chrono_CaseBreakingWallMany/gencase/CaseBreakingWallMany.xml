<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:34:41">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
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
            <definition dp="0.02" comment="Initial inter-particle distance" units_comment="metres (m)">
                <pointmin x="-1" y="-4" z="-1" />
                <pointmax x="12.5" y="4" z="7" />
            </definition>
            <commands>
                <list name="Block" printcall="false">
                    <drawbox>
                        <boxfill>all</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="0.2" y="0.2" z="0.2" />
                    </drawbox>
                    <setmknextbound next="true" />
                    <move x="0" y="0.22" z="0" />
                </list>
                <list name="BlockRow1" printcall="false">
                    <matrixsave />
                    <runlist name="Block" times="12" />
                    <matrixload />
                    <move x="0" y="0" z="0.22" />
                </list>
                <list name="BlockRow2" printcall="false">
                    <matrixsave />
                    <move x="0" y="-0.11" z="0" />
                    <runlist name="Block" times="13" />
                    <matrixload />
                    <move x="0" y="0" z="0.22" />
                </list>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.0" y="-3.0" z="-0.1" />
                        <size x="8.0" y="6.0" z="0.1" />
                    </drawbox>
                    <drawbox>
                        <boxfill>all^top</boxfill>
                        <point x="0.0" y="-3.0" z="0.0" />
                        <size x="8.0" y="6.0" z="3.0" />
                    </drawbox>
                    <shapeout file="Domain" reset="true" />
                    <!-- Sphere as a bullet -->
                    <setmkbound mk="10" />
                    <drawsphere radius="0.2" mask="1">
                        <point x="7.5" y="0" z="0.25" />
                    </drawsphere>
                    <_shapeout file="Ball" />
                    <!-- Wall of boxes -->
                    <setmkbound mk="51" />
                    <move x="4.20" y="-1.3" z="0.05" />
                    <runlist name="BlockRow1" />
                    <runlist name="BlockRow2" />
                    <runlist name="BlockRow1" />
                    <runlist name="BlockRow2" />
                    <runlist name="BlockRow1" />
                    <runlist name="BlockRow2" />
                    <runlist name="BlockRow1" />
                    <runlist name="BlockRow2" />
                    <runlist name="BlockRow1" />
                    <_shapeout file="Boxes" />
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="10" relativeweight="30" property="steel">
                <linearvel>
                    <vel time="0" x="0" y="0" z="1" />
                    <vel time="0.50" x="0" y="0" z="1" />
                    <vel time="0.50" x="0" y="0" z="0" />
                    <vel time="0.60" x="0" y="0" z="0" />
                    <vel time="0.60" x="-5" y="0" z="0.1" />
                    <vel time="2.02" x="-5" y="0" z="0.1" />
                    <vel time="2.02" x="0" y="0" z="0" />
                    <vel time="2.20" x="0" y="0" z="0" />
                    <vel time="2.20" x="none" y="none" z="none" />
                </linearvel>
            </floating>
            <floating mkbound="51-162" relativeweight="1" property="soft-wood" />
        </floatings>
        <properties>
            <propertyfile file="Floating_Materials.xml" path="materials" />
            <links>
                <link mkbound="0" property="steel" comment="Property for the fixed bound" />
            </links>
        </properties>
    </casedef>
    <execution>
        <special>
            <chrono>
                <_savedata value="0.02" comment="Saves CSV with data exchange for each time interval (0=all steps)" />
                <schemescale value="1" comment="Scale used to create the initial scheme of Chrono objects (default=1)" />
                <collision activate="true">
                    <distancedp value="0.5" comment="Allowed collision overlap according Dp (default=0.5)" />
                    <contactmethod value="0" comment="Contact method type. 0:NSC (Non Smooth Contacts), 1:SMC (SMooth Contacts). (default=0)" />
                    <ompthreads value="0" comment="Number of threads by host for parallel execution. 0:Multi-Core, 1:Single-Core (default=1)" />
                </collision>
                <bodyfixed id="domain" mkbound="0" modelfile="AutoActual" modelnormal="invert" />
                <bodyfloating id="ball" mkbound="10" modelfile="AutoActual" />
                <bodyfloating id="box" mkbound="51-162" modelfile="AutoActual" />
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
            <parameter key="TimeMax" value="4.0" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
        <particles np="1002272" nb="1002272" nbf="934206" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="0" y="-3" z="-0.1" />
                    <posmax x="8" y="3" z="3" />
                </positions>
                <fixed count="934206" id="0-934205" mkcount="1" mkvalues="10" />
                <floating count="68066" id="934206-1002271" mkcount="113" mkvalues="20,61-172" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="934206" property="steel" />
            <floating mkbound="10" mk="20" begin="934206" count="4945" property="steel">
                <massbody value="1186.8" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="7.5" y="-1.91286e-17" z="0.26" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="21.2049" v12="5.82034e-16" v13="1.2948e-16" />
                    <values v21="5.82034e-16" v22="21.2049" v23="6.14092e-18" />
                    <values v31="1.2948e-16" v32="6.14092e-18" v33="21.2049" />
                </inertia>
                <linearvel units_comment="m/s">
                    <vel time="0" x="0" y="0" z="1" />
                    <vel time="0.5" x="0" y="0" z="1" />
                    <vel time="0.5" x="0" y="0" z="0" />
                    <vel time="0.6" x="0" y="0" z="0" />
                    <vel time="0.6" x="-5" y="0" z="0.1" />
                    <vel time="2.02" x="-5" y="0" z="0.1" />
                    <vel time="2.02" x="0" y="0" z="0" />
                    <vel time="2.2" x="0" y="0" z="0" />
                    <vel time="2.2" x="none" y="none" z="none" />
                </linearvel>
            </floating>
            <floating mkbound="51" mk="61" begin="939151" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-1.2" z="0.16" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-9.99201e-19" v13="1.38778e-20" />
                    <values v21="-9.99201e-19" v22="0.05408" v23="0" />
                    <values v31="1.38778e-20" v32="0" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="52" mk="62" begin="939753" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.98" z="0.16" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-5.55112e-19" v13="1.38778e-20" />
                    <values v21="-5.55112e-19" v22="0.05408" v23="1.38778e-20" />
                    <values v31="1.38778e-20" v32="1.38778e-20" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="53" mk="63" begin="940355" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.76" z="0.16" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="2.77556e-18" v13="1.38778e-20" />
                    <values v21="2.77556e-18" v22="0.05408" v23="-1.38778e-19" />
                    <values v31="1.38778e-20" v32="-1.38778e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="54" mk="64" begin="940957" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.54" z="0.16" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-1.94289e-19" v13="1.38778e-20" />
                    <values v21="-1.94289e-19" v22="0.05408" v23="-6.10623e-19" />
                    <values v31="1.38778e-20" v32="-6.10623e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="55" mk="65" begin="941559" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.32" z="0.16" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="1.11022e-19" v13="1.38778e-20" />
                    <values v21="1.11022e-19" v22="0.05408" v23="-7.07767e-19" />
                    <values v31="1.38778e-20" v32="-7.07767e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="56" mk="66" begin="942161" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.1" z="0.16" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-1.05471e-18" v13="1.38778e-20" />
                    <values v21="-1.05471e-18" v22="0.05408" v23="4.996e-19" />
                    <values v31="1.38778e-20" v32="4.996e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="57" mk="67" begin="942763" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.12" z="0.16" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="4.19109e-18" v13="1.38778e-20" />
                    <values v21="4.19109e-18" v22="0.05408" v23="-1.11022e-19" />
                    <values v31="1.38778e-20" v32="-1.11022e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="58" mk="68" begin="943365" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.34" z="0.16" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-5.55112e-19" v13="1.38778e-20" />
                    <values v21="-5.55112e-19" v22="0.05408" v23="0" />
                    <values v31="1.38778e-20" v32="0" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="59" mk="69" begin="943967" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.56" z="0.16" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="3.88578e-18" v13="1.38778e-20" />
                    <values v21="3.88578e-18" v22="0.05408" v23="-8.32667e-20" />
                    <values v31="1.38778e-20" v32="-8.32667e-20" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="60" mk="70" begin="944569" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.78" z="0.16" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-6.38378e-19" v13="1.38778e-20" />
                    <values v21="-6.38378e-19" v22="0.05408" v23="-1.249e-19" />
                    <values v31="1.38778e-20" v32="-1.249e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="61" mk="71" begin="945171" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="1" z="0.16" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-3.33067e-19" v13="1.38778e-20" />
                    <values v21="-3.33067e-19" v22="0.05408" v23="5.82867e-19" />
                    <values v31="1.38778e-20" v32="5.82867e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="62" mk="72" begin="945773" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="1.22" z="0.16" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-4.63518e-18" v13="1.38778e-20" />
                    <values v21="-4.63518e-18" v22="0.05408" v23="0" />
                    <values v31="1.38778e-20" v32="0" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="63" mk="73" begin="946375" count="481" property="soft-wood">
                <massbody value="3.848" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-1.32516" z="0.38" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0380929" v12="-6.35603e-18" v13="-2.77556e-20" />
                    <values v21="-6.35603e-18" v22="0.046336" v23="5.27356e-19" />
                    <values v31="-2.77556e-20" v32="5.27356e-19" v33="0.0380929" />
                </inertia>
            </floating>
            <floating mkbound="64" mk="74" begin="946856" count="642" property="soft-wood">
                <massbody value="5.136" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-1.09" z="0.38" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0631696" v12="-8.04912e-19" v13="9.71445e-20" />
                    <values v21="-8.04912e-19" v22="0.058368" v23="5.96745e-19" />
                    <values v31="9.71445e-20" v32="5.96745e-19" v33="0.0631696" />
                </inertia>
            </floating>
            <floating mkbound="65" mk="75" begin="947498" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.87" z="0.38" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="4.71845e-19" v13="-5.68989e-19" />
                    <values v21="4.71845e-19" v22="0.049792" v23="-1.38778e-20" />
                    <values v31="-5.68989e-19" v32="-1.38778e-20" v33="0.0459536" />
                </inertia>
            </floating>
            <floating mkbound="66" mk="76" begin="948060" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.65" z="0.38" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="-7.77156e-19" v13="-5.68989e-19" />
                    <values v21="-7.77156e-19" v22="0.049792" v23="-1.17961e-18" />
                    <values v31="-5.68989e-19" v32="-1.17961e-18" v33="0.0459536" />
                </inertia>
            </floating>
            <floating mkbound="67" mk="77" begin="948622" count="521" property="soft-wood">
                <massbody value="4.168" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.455547" z="0.38" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0448646" v12="-8.74301e-18" v13="-5.55112e-19" />
                    <values v21="-8.74301e-18" v22="0.050624" v23="1.04083e-18" />
                    <values v31="-5.55112e-19" v32="1.04083e-18" v33="0.0448646" />
                </inertia>
            </floating>
            <floating mkbound="68" mk="78" begin="949143" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.22" z="0.38" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-4.85723e-18" v13="-4.16334e-20" />
                    <values v21="-4.85723e-18" v22="0.05408" v23="-5.96745e-19" />
                    <values v31="-4.16334e-20" v32="-5.96745e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="69" mk="79" begin="949745" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-3.02453e-17" z="0.38" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="5.02376e-18" v13="-4.16334e-20" />
                    <values v21="5.02376e-18" v22="0.05408" v23="1.38778e-19" />
                    <values v31="-4.16334e-20" v32="1.38778e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="70" mk="80" begin="950347" count="481" property="soft-wood">
                <massbody value="3.848" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.214844" z="0.38" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0380929" v12="4.71845e-19" v13="-2.77556e-20" />
                    <values v21="4.71845e-19" v22="0.046336" v23="1.249e-18" />
                    <values v31="-2.77556e-20" v32="1.249e-18" v33="0.0380929" />
                </inertia>
            </floating>
            <floating mkbound="71" mk="81" begin="950828" count="521" property="soft-wood">
                <massbody value="4.168" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.424453" z="0.38" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0448646" v12="-1.15741e-17" v13="-5.55112e-19" />
                    <values v21="-1.15741e-17" v22="0.050624" v23="1.3739e-18" />
                    <values v31="-5.55112e-19" v32="1.3739e-18" v33="0.0448646" />
                </inertia>
            </floating>
            <floating mkbound="72" mk="82" begin="951349" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.66" z="0.38" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="3.66374e-18" v13="-4.16334e-20" />
                    <values v21="3.66374e-18" v22="0.05408" v23="2.77556e-20" />
                    <values v31="-4.16334e-20" v32="2.77556e-20" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="73" mk="83" begin="951951" count="481" property="soft-wood">
                <massbody value="3.848" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.874844" z="0.38" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0380929" v12="-8.74301e-18" v13="-2.77556e-20" />
                    <values v21="-8.74301e-18" v22="0.046336" v23="1.249e-18" />
                    <values v31="-2.77556e-20" v32="1.249e-18" v33="0.0380929" />
                </inertia>
            </floating>
            <floating mkbound="74" mk="84" begin="952432" count="521" property="soft-wood">
                <massbody value="4.168" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="1.08445" z="0.38" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0448646" v12="-1.06859e-17" v13="-5.55112e-19" />
                    <values v21="-1.06859e-17" v22="0.050624" v23="1.3739e-18" />
                    <values v31="-5.55112e-19" v32="1.3739e-18" v33="0.0448646" />
                </inertia>
            </floating>
            <floating mkbound="75" mk="85" begin="952953" count="642" property="soft-wood">
                <massbody value="5.136" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="1.33" z="0.38" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0631696" v12="3.08087e-18" v13="9.71445e-20" />
                    <values v21="3.08087e-18" v22="0.058368" v23="7.21645e-19" />
                    <values v31="9.71445e-20" v32="7.21645e-19" v33="0.0631696" />
                </inertia>
            </floating>
            <floating mkbound="76" mk="86" begin="953595" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-1.2" z="0.6" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-9.99201e-19" v13="-6.93889e-20" />
                    <values v21="-9.99201e-19" v22="0.05408" v23="1.38778e-20" />
                    <values v31="-6.93889e-20" v32="1.38778e-20" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="77" mk="87" begin="954197" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.98" z="0.6" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-5.55112e-19" v13="-6.93889e-20" />
                    <values v21="-5.55112e-19" v22="0.05408" v23="-1.249e-19" />
                    <values v31="-6.93889e-20" v32="-1.249e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="78" mk="88" begin="954799" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.76" z="0.6" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="2.77556e-18" v13="-6.93889e-20" />
                    <values v21="2.77556e-18" v22="0.05408" v23="0" />
                    <values v31="-6.93889e-20" v32="0" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="79" mk="89" begin="955401" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.54" z="0.6" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-1.94289e-19" v13="-6.93889e-20" />
                    <values v21="-1.94289e-19" v22="0.05408" v23="-1.94289e-19" />
                    <values v31="-6.93889e-20" v32="-1.94289e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="80" mk="90" begin="956003" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.32" z="0.6" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="1.11022e-19" v13="-6.93889e-20" />
                    <values v21="1.11022e-19" v22="0.05408" v23="-5.82867e-19" />
                    <values v31="-6.93889e-20" v32="-5.82867e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="81" mk="91" begin="956605" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.1" z="0.6" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-1.05471e-18" v13="-6.93889e-20" />
                    <values v21="-1.05471e-18" v22="0.05408" v23="4.996e-19" />
                    <values v31="-6.93889e-20" v32="4.996e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="82" mk="92" begin="957207" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.12" z="0.6" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="4.19109e-18" v13="-6.93889e-20" />
                    <values v21="4.19109e-18" v22="0.05408" v23="1.38778e-20" />
                    <values v31="-6.93889e-20" v32="1.38778e-20" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="83" mk="93" begin="957809" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.34" z="0.6" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-5.55112e-19" v13="-6.93889e-20" />
                    <values v21="-5.55112e-19" v22="0.05408" v23="-2.77556e-20" />
                    <values v31="-6.93889e-20" v32="-2.77556e-20" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="84" mk="94" begin="958411" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.56" z="0.6" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="3.88578e-18" v13="-6.93889e-20" />
                    <values v21="3.88578e-18" v22="0.05408" v23="-4.16334e-20" />
                    <values v31="-6.93889e-20" v32="-4.16334e-20" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="85" mk="95" begin="959013" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.78" z="0.6" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-6.38378e-19" v13="-6.93889e-20" />
                    <values v21="-6.38378e-19" v22="0.05408" v23="1.38778e-20" />
                    <values v31="-6.93889e-20" v32="1.38778e-20" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="86" mk="96" begin="959615" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="1" z="0.6" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-3.33067e-19" v13="-6.93889e-20" />
                    <values v21="-3.33067e-19" v22="0.05408" v23="-1.38778e-20" />
                    <values v31="-6.93889e-20" v32="-1.38778e-20" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="87" mk="97" begin="960217" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="1.22" z="0.6" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-4.63518e-18" v13="-6.93889e-20" />
                    <values v21="-4.63518e-18" v22="0.05408" v23="8.32667e-20" />
                    <values v31="-6.93889e-20" v32="8.32667e-20" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="88" mk="98" begin="960819" count="481" property="soft-wood">
                <massbody value="3.848" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-1.32516" z="0.82" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0380929" v12="-6.35603e-18" v13="1.94289e-19" />
                    <values v21="-6.35603e-18" v22="0.046336" v23="3.02536e-18" />
                    <values v31="1.94289e-19" v32="3.02536e-18" v33="0.0380929" />
                </inertia>
            </floating>
            <floating mkbound="89" mk="99" begin="961300" count="642" property="soft-wood">
                <massbody value="5.136" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-1.09" z="0.82" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0631696" v12="-8.04912e-19" v13="-7.21645e-19" />
                    <values v21="-8.04912e-19" v22="0.058368" v23="5.96745e-19" />
                    <values v31="-7.21645e-19" v32="5.96745e-19" v33="0.0631696" />
                </inertia>
            </floating>
            <floating mkbound="90" mk="100" begin="961942" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.87" z="0.82" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="4.71845e-19" v13="-3.60822e-19" />
                    <values v21="4.71845e-19" v22="0.049792" v23="4.16334e-20" />
                    <values v31="-3.60822e-19" v32="4.16334e-20" v33="0.0459536" />
                </inertia>
            </floating>
            <floating mkbound="91" mk="101" begin="962504" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.65" z="0.82" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="-7.77156e-19" v13="-3.60822e-19" />
                    <values v21="-7.77156e-19" v22="0.049792" v23="-5.82867e-19" />
                    <values v31="-3.60822e-19" v32="-5.82867e-19" v33="0.0459536" />
                </inertia>
            </floating>
            <floating mkbound="92" mk="102" begin="963066" count="521" property="soft-wood">
                <massbody value="4.168" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.455547" z="0.82" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0448646" v12="-8.74301e-18" v13="6.245e-19" />
                    <values v21="-8.74301e-18" v22="0.050624" v23="3.4972e-18" />
                    <values v31="6.245e-19" v32="3.4972e-18" v33="0.0448646" />
                </inertia>
            </floating>
            <floating mkbound="93" mk="103" begin="963587" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.22" z="0.82" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-4.85723e-18" v13="-4.16334e-19" />
                    <values v21="-4.85723e-18" v22="0.05408" v23="2.77556e-20" />
                    <values v31="-4.16334e-19" v32="2.77556e-20" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="94" mk="104" begin="964189" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-3.02453e-17" z="0.82" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="5.02376e-18" v13="-4.16334e-19" />
                    <values v21="5.02376e-18" v22="0.05408" v23="-1.38778e-20" />
                    <values v31="-4.16334e-19" v32="-1.38778e-20" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="95" mk="105" begin="964791" count="481" property="soft-wood">
                <massbody value="3.848" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.214844" z="0.82" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0380929" v12="4.71845e-19" v13="1.94289e-19" />
                    <values v21="4.71845e-19" v22="0.046336" v23="3.08087e-18" />
                    <values v31="1.94289e-19" v32="3.08087e-18" v33="0.0380929" />
                </inertia>
            </floating>
            <floating mkbound="96" mk="106" begin="965272" count="521" property="soft-wood">
                <massbody value="4.168" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.424453" z="0.82" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0448646" v12="-1.15741e-17" v13="6.245e-19" />
                    <values v21="-1.15741e-17" v22="0.050624" v23="3.59435e-18" />
                    <values v31="6.245e-19" v32="3.59435e-18" v33="0.0448646" />
                </inertia>
            </floating>
            <floating mkbound="97" mk="107" begin="965793" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.66" z="0.82" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="3.66374e-18" v13="-4.16334e-19" />
                    <values v21="3.66374e-18" v22="0.05408" v23="-1.249e-19" />
                    <values v31="-4.16334e-19" v32="-1.249e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="98" mk="108" begin="966395" count="481" property="soft-wood">
                <massbody value="3.848" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.874844" z="0.82" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0380929" v12="-8.74301e-18" v13="1.94289e-19" />
                    <values v21="-8.74301e-18" v22="0.046336" v23="3.08087e-18" />
                    <values v31="1.94289e-19" v32="3.08087e-18" v33="0.0380929" />
                </inertia>
            </floating>
            <floating mkbound="99" mk="109" begin="966876" count="521" property="soft-wood">
                <massbody value="4.168" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="1.08445" z="0.82" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0448646" v12="-1.06859e-17" v13="6.245e-19" />
                    <values v21="-1.06859e-17" v22="0.050624" v23="3.09475e-18" />
                    <values v31="6.245e-19" v32="3.09475e-18" v33="0.0448646" />
                </inertia>
            </floating>
            <floating mkbound="100" mk="110" begin="967397" count="642" property="soft-wood">
                <massbody value="5.136" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="1.33" z="0.82" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0631696" v12="3.08087e-18" v13="-7.21645e-19" />
                    <values v21="3.08087e-18" v22="0.058368" v23="5.96745e-19" />
                    <values v31="-7.21645e-19" v32="5.96745e-19" v33="0.0631696" />
                </inertia>
            </floating>
            <floating mkbound="101" mk="111" begin="968039" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-1.2" z="1.03" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="3.33067e-19" v13="5.55112e-20" />
                    <values v21="3.33067e-19" v22="0.0459536" v23="5.96745e-19" />
                    <values v31="5.55112e-20" v32="5.96745e-19" v33="0.049792" />
                </inertia>
            </floating>
            <floating mkbound="102" mk="112" begin="968601" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.98" z="1.03" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="-1.16573e-18" v13="5.55112e-20" />
                    <values v21="-1.16573e-18" v22="0.0459536" v23="7.21645e-19" />
                    <values v31="5.55112e-20" v32="7.21645e-19" v33="0.049792" />
                </inertia>
            </floating>
            <floating mkbound="103" mk="113" begin="969163" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.76" z="1.03" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="6.66134e-19" v13="5.55112e-20" />
                    <values v21="6.66134e-19" v22="0.0459536" v23="-1.11022e-19" />
                    <values v31="5.55112e-20" v32="-1.11022e-19" v33="0.049792" />
                </inertia>
            </floating>
            <floating mkbound="104" mk="114" begin="969725" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.54" z="1.03" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="-1.60982e-18" v13="5.55112e-20" />
                    <values v21="-1.60982e-18" v22="0.0459536" v23="-1.38778e-20" />
                    <values v31="5.55112e-20" v32="-1.38778e-20" v33="0.049792" />
                </inertia>
            </floating>
            <floating mkbound="105" mk="115" begin="970287" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.32" z="1.03" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="-1.16573e-18" v13="5.55112e-20" />
                    <values v21="-1.16573e-18" v22="0.0459536" v23="-4.16334e-20" />
                    <values v31="5.55112e-20" v32="-4.16334e-20" v33="0.049792" />
                </inertia>
            </floating>
            <floating mkbound="106" mk="116" begin="970849" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.1" z="1.03" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="-1.85962e-18" v13="5.55112e-20" />
                    <values v21="-1.85962e-18" v22="0.0459536" v23="-1.11022e-19" />
                    <values v31="5.55112e-20" v32="-1.11022e-19" v33="0.049792" />
                </inertia>
            </floating>
            <floating mkbound="107" mk="117" begin="971411" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.12" z="1.03" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="-7.49401e-19" v13="5.55112e-20" />
                    <values v21="-7.49401e-19" v22="0.0459536" v23="-1.94289e-19" />
                    <values v31="5.55112e-20" v32="-1.94289e-19" v33="0.049792" />
                </inertia>
            </floating>
            <floating mkbound="108" mk="118" begin="971973" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.34" z="1.03" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="1.94289e-18" v13="5.55112e-20" />
                    <values v21="1.94289e-18" v22="0.0459536" v23="9.71445e-20" />
                    <values v31="5.55112e-20" v32="9.71445e-20" v33="0.049792" />
                </inertia>
            </floating>
            <floating mkbound="109" mk="119" begin="972535" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.56" z="1.03" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="1.36002e-18" v13="5.55112e-20" />
                    <values v21="1.36002e-18" v22="0.0459536" v23="1.249e-19" />
                    <values v31="5.55112e-20" v32="1.249e-19" v33="0.049792" />
                </inertia>
            </floating>
            <floating mkbound="110" mk="120" begin="973097" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.78" z="1.03" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="-3.44169e-18" v13="5.55112e-20" />
                    <values v21="-3.44169e-18" v22="0.0459536" v23="-2.77556e-20" />
                    <values v31="5.55112e-20" v32="-2.77556e-20" v33="0.049792" />
                </inertia>
            </floating>
            <floating mkbound="111" mk="121" begin="973659" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="1" z="1.03" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="-2.33147e-18" v13="5.55112e-20" />
                    <values v21="-2.33147e-18" v22="0.0459536" v23="1.11022e-19" />
                    <values v31="5.55112e-20" v32="1.11022e-19" v33="0.049792" />
                </inertia>
            </floating>
            <floating mkbound="112" mk="122" begin="974221" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="1.22" z="1.03" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="-3.19189e-18" v13="5.55112e-20" />
                    <values v21="-3.19189e-18" v22="0.0459536" v23="1.11022e-19" />
                    <values v31="5.55112e-20" v32="1.11022e-19" v33="0.049792" />
                </inertia>
            </floating>
            <floating mkbound="113" mk="123" begin="974783" count="452" property="soft-wood">
                <massbody value="3.616" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-1.32434" z="1.25" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.032108" v12="-6.68909e-18" v13="2.498e-19" />
                    <values v21="-6.68909e-18" v22="0.0395296" v23="3.88578e-18" />
                    <values v31="2.498e-19" v32="3.88578e-18" v33="0.0353304" />
                </inertia>
            </floating>
            <floating mkbound="114" mk="124" begin="975235" count="600" property="soft-wood">
                <massbody value="4.8" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-1.09" z="1.25" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-1.69309e-18" v13="-3.33067e-19" />
                    <values v21="-1.69309e-18" v22="0.049632" v23="-2.77556e-20" />
                    <values v31="-3.33067e-19" v32="-2.77556e-20" v33="0.058208" />
                </inertia>
            </floating>
            <floating mkbound="115" mk="125" begin="975835" count="524" property="soft-wood">
                <massbody value="4.192" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.87" z="1.25" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0387264" v12="2.88658e-18" v13="-6.93889e-20" />
                    <values v21="2.88658e-18" v22="0.0422752" v23="-2.77556e-20" />
                    <values v31="-6.93889e-20" v32="-2.77556e-20" v33="0.0422752" />
                </inertia>
            </floating>
            <floating mkbound="116" mk="126" begin="976359" count="524" property="soft-wood">
                <massbody value="4.192" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.65" z="1.25" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0387264" v12="-2.30371e-18" v13="-6.93889e-20" />
                    <values v21="-2.30371e-18" v22="0.0422752" v23="-2.77556e-20" />
                    <values v31="-6.93889e-20" v32="-2.77556e-20" v33="0.0422752" />
                </inertia>
            </floating>
            <floating mkbound="117" mk="127" begin="976883" count="490" property="soft-wood">
                <massbody value="3.92" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.454694" z="1.25" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0381376" v12="-1.00198e-17" v13="-8.60423e-19" />
                    <values v21="-1.00198e-17" v22="0.043208" v23="4.48253e-18" />
                    <values v31="-8.60423e-19" v32="4.48253e-18" v33="0.0416496" />
                </inertia>
            </floating>
            <floating mkbound="118" mk="128" begin="977373" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.22" z="1.25" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="-1.44329e-18" v13="8.32667e-20" />
                    <values v21="-1.44329e-18" v22="0.0459536" v23="-1.11022e-19" />
                    <values v31="8.32667e-20" v32="-1.11022e-19" v33="0.049792" />
                </inertia>
            </floating>
            <floating mkbound="119" mk="129" begin="977935" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-2.68666e-17" z="1.25" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="4.69069e-18" v13="8.32667e-20" />
                    <values v21="4.69069e-18" v22="0.0459536" v23="2.77556e-20" />
                    <values v31="8.32667e-20" v32="2.77556e-20" v33="0.049792" />
                </inertia>
            </floating>
            <floating mkbound="120" mk="130" begin="978497" count="452" property="soft-wood">
                <massbody value="3.616" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.215664" z="1.25" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.032108" v12="-4.63518e-18" v13="2.498e-19" />
                    <values v21="-4.63518e-18" v22="0.0395296" v23="4.30211e-18" />
                    <values v31="2.498e-19" v32="4.30211e-18" v33="0.0353304" />
                </inertia>
            </floating>
            <floating mkbound="121" mk="131" begin="978949" count="490" property="soft-wood">
                <massbody value="3.92" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.425306" z="1.25" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0381376" v12="-1.29896e-17" v13="-8.60423e-19" />
                    <values v21="-1.29896e-17" v22="0.043208" v23="4.77396e-18" />
                    <values v31="-8.60423e-19" v32="4.77396e-18" v33="0.0416496" />
                </inertia>
            </floating>
            <floating mkbound="122" mk="132" begin="979439" count="562" property="soft-wood">
                <massbody value="4.496" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.66" z="1.25" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0459536" v12="1.38778e-19" v13="8.32667e-20" />
                    <values v21="1.38778e-19" v22="0.0459536" v23="4.16334e-20" />
                    <values v31="8.32667e-20" v32="4.16334e-20" v33="0.049792" />
                </inertia>
            </floating>
            <floating mkbound="123" mk="133" begin="980001" count="452" property="soft-wood">
                <massbody value="3.616" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.875664" z="1.25" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.032108" v12="-3.58047e-18" v13="2.498e-19" />
                    <values v21="-3.58047e-18" v22="0.0395296" v23="3.98293e-18" />
                    <values v31="2.498e-19" v32="3.98293e-18" v33="0.0353304" />
                </inertia>
            </floating>
            <floating mkbound="124" mk="134" begin="980453" count="490" property="soft-wood">
                <massbody value="3.92" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="1.08531" z="1.25" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0381376" v12="-1.23235e-17" v13="-8.60423e-19" />
                    <values v21="-1.23235e-17" v22="0.043208" v23="4.8711e-18" />
                    <values v31="-8.60423e-19" v32="4.8711e-18" v33="0.0416496" />
                </inertia>
            </floating>
            <floating mkbound="125" mk="135" begin="980943" count="600" property="soft-wood">
                <massbody value="4.8" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="1.33" z="1.25" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-5.10703e-18" v13="-3.33067e-19" />
                    <values v21="-5.10703e-18" v22="0.049632" v23="-8.32667e-20" />
                    <values v31="-3.33067e-19" v32="-8.32667e-20" v33="0.058208" />
                </inertia>
            </floating>
            <floating mkbound="126" mk="136" begin="981543" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-1.2" z="1.48" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-9.99201e-19" v13="1.249e-19" />
                    <values v21="-9.99201e-19" v22="0.05408" v23="0" />
                    <values v31="1.249e-19" v32="0" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="127" mk="137" begin="982145" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.98" z="1.48" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-5.55112e-19" v13="1.249e-19" />
                    <values v21="-5.55112e-19" v22="0.05408" v23="5.68989e-19" />
                    <values v31="1.249e-19" v32="5.68989e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="128" mk="138" begin="982747" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.76" z="1.48" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="2.77556e-18" v13="1.249e-19" />
                    <values v21="2.77556e-18" v22="0.05408" v23="6.10623e-19" />
                    <values v31="1.249e-19" v32="6.10623e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="129" mk="139" begin="983349" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.54" z="1.48" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-1.94289e-19" v13="1.249e-19" />
                    <values v21="-1.94289e-19" v22="0.05408" v23="2.77556e-20" />
                    <values v31="1.249e-19" v32="2.77556e-20" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="130" mk="140" begin="983951" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.32" z="1.48" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="1.11022e-19" v13="1.249e-19" />
                    <values v21="1.11022e-19" v22="0.05408" v23="-7.21645e-19" />
                    <values v31="1.249e-19" v32="-7.21645e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="131" mk="141" begin="984553" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.1" z="1.48" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-1.05471e-18" v13="1.249e-19" />
                    <values v21="-1.05471e-18" v22="0.05408" v23="6.38378e-19" />
                    <values v31="1.249e-19" v32="6.38378e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="132" mk="142" begin="985155" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.12" z="1.48" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="4.19109e-18" v13="1.249e-19" />
                    <values v21="4.19109e-18" v22="0.05408" v23="-1.249e-19" />
                    <values v31="1.249e-19" v32="-1.249e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="133" mk="143" begin="985757" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.34" z="1.48" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-5.55112e-19" v13="1.249e-19" />
                    <values v21="-5.55112e-19" v22="0.05408" v23="-1.11022e-19" />
                    <values v31="1.249e-19" v32="-1.11022e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="134" mk="144" begin="986359" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.56" z="1.48" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="3.88578e-18" v13="1.249e-19" />
                    <values v21="3.88578e-18" v22="0.05408" v23="1.38778e-20" />
                    <values v31="1.249e-19" v32="1.38778e-20" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="135" mk="145" begin="986961" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.78" z="1.48" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-6.38378e-19" v13="1.249e-19" />
                    <values v21="-6.38378e-19" v22="0.05408" v23="-2.22045e-19" />
                    <values v31="1.249e-19" v32="-2.22045e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="136" mk="146" begin="987563" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="1" z="1.48" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-3.33067e-19" v13="1.249e-19" />
                    <values v21="-3.33067e-19" v22="0.05408" v23="-5.13478e-19" />
                    <values v31="1.249e-19" v32="-5.13478e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="137" mk="147" begin="988165" count="602" property="soft-wood">
                <massbody value="4.816" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="1.22" z="1.48" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05408" v12="-4.63518e-18" v13="1.249e-19" />
                    <values v21="-4.63518e-18" v22="0.05408" v23="1.11022e-19" />
                    <values v31="1.249e-19" v32="1.11022e-19" v33="0.05408" />
                </inertia>
            </floating>
            <floating mkbound="138" mk="148" begin="988767" count="426" property="soft-wood">
                <massbody value="3.408" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-1.33357" z="1.68709" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0306637" v12="-6.88338e-18" v13="-1.02696e-18" />
                    <values v21="-6.88338e-18" v22="0.0396079" v23="0.003237" />
                    <values v31="-1.02696e-18" v32="0.003237" v33="0.0338718" />
                </inertia>
            </floating>
            <floating mkbound="139" mk="149" begin="989193" count="510" property="soft-wood">
                <massbody value="4.08" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-1.09" z="1.67412" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0448428" v12="3.46945e-18" v13="-2.40086e-18" />
                    <values v21="3.46945e-18" v22="0.0408508" v23="-6.56419e-18" />
                    <values v31="-2.40086e-18" v32="-6.56419e-18" v33="0.053912" />
                </inertia>
            </floating>
            <floating mkbound="140" mk="150" begin="989703" count="452" property="soft-wood">
                <massbody value="3.616" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.87" z="1.67566" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.032108" v12="1.38778e-19" v13="-7.71605e-18" />
                    <values v21="1.38778e-19" v22="0.0353304" v23="2.498e-19" />
                    <values v31="-7.71605e-18" v32="2.498e-19" v33="0.0395296" />
                </inertia>
            </floating>
            <floating mkbound="141" mk="151" begin="990155" count="452" property="soft-wood">
                <massbody value="3.616" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.65" z="1.67566" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.032108" v12="-1.69309e-18" v13="-7.71605e-18" />
                    <values v21="-1.69309e-18" v22="0.0353304" v23="-1.1241e-18" />
                    <values v31="-7.71605e-18" v32="-1.1241e-18" v33="0.0395296" />
                </inertia>
            </floating>
            <floating mkbound="142" mk="152" begin="990607" count="400" property="soft-wood">
                <massbody value="3.2" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.46025" z="1.66975" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0280796" v12="-1.25455e-17" v13="-9.82547e-18" />
                    <values v21="-1.25455e-17" v22="0.0341438" v23="0.0019602" />
                    <values v31="-9.82547e-18" v32="0.0019602" v33="0.0368158" />
                </inertia>
            </floating>
            <floating mkbound="143" mk="153" begin="991007" count="481" property="soft-wood">
                <massbody value="3.848" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.22" z="1.67484" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0380929" v12="-3.19189e-18" v13="-5.32907e-18" />
                    <values v21="-3.19189e-18" v22="0.0380929" v23="3.44169e-18" />
                    <values v31="-5.32907e-18" v32="3.44169e-18" v33="0.046336" />
                </inertia>
            </floating>
            <floating mkbound="144" mk="154" begin="991488" count="481" property="soft-wood">
                <massbody value="3.848" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-4.80096e-17" z="1.67484" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0380929" v12="1.85962e-18" v13="-5.32907e-18" />
                    <values v21="1.85962e-18" v22="0.0380929" v23="8.59035e-18" />
                    <values v31="-5.32907e-18" v32="8.59035e-18" v33="0.046336" />
                </inertia>
            </floating>
            <floating mkbound="145" mk="155" begin="991969" count="371" property="soft-wood">
                <massbody value="2.968" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.21035" z="1.67035" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0235177" v12="-6.32827e-18" v13="-7.97973e-18" />
                    <values v21="-6.32827e-18" v22="0.0314068" v23="0.00172916" />
                    <values v31="-7.97973e-18" v32="0.00172916" v33="0.0314068" />
                </inertia>
            </floating>
            <floating mkbound="146" mk="156" begin="992340" count="400" property="soft-wood">
                <massbody value="3.2" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.41975" z="1.66975" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0280796" v12="-1.28508e-17" v13="-9.82547e-18" />
                    <values v21="-1.28508e-17" v22="0.0341438" v23="0.0019602" />
                    <values v31="-9.82547e-18" v32="0.0019602" v33="0.0368158" />
                </inertia>
            </floating>
            <floating mkbound="147" mk="157" begin="992740" count="481" property="soft-wood">
                <massbody value="3.848" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.66" z="1.67484" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0380929" v12="-4.66294e-18" v13="-5.32907e-18" />
                    <values v21="-4.66294e-18" v22="0.0380929" v23="-2.56739e-18" />
                    <values v31="-5.32907e-18" v32="-2.56739e-18" v33="0.046336" />
                </inertia>
            </floating>
            <floating mkbound="148" mk="158" begin="993221" count="371" property="soft-wood">
                <massbody value="2.968" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.87035" z="1.67035" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0235177" v12="-8.40994e-18" v13="-7.97973e-18" />
                    <values v21="-8.40994e-18" v22="0.0314068" v23="0.00172916" />
                    <values v31="-7.97973e-18" v32="0.00172916" v33="0.0314068" />
                </inertia>
            </floating>
            <floating mkbound="149" mk="159" begin="993592" count="400" property="soft-wood">
                <massbody value="3.2" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="1.07975" z="1.66975" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0280796" v12="-4.19109e-18" v13="-9.82547e-18" />
                    <values v21="-4.19109e-18" v22="0.0341438" v23="0.0019602" />
                    <values v31="-9.82547e-18" v32="0.0019602" v33="0.0368158" />
                </inertia>
            </floating>
            <floating mkbound="150" mk="160" begin="993992" count="576" property="soft-wood">
                <massbody value="4.608" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="1.33688" z="1.68854" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.05455" v12="8.10463e-18" v13="-2.9976e-18" />
                    <values v21="8.10463e-18" v22="0.050371" v23="-0.003531" />
                    <values v31="-2.9976e-18" v32="-0.003531" v33="0.058323" />
                </inertia>
            </floating>
            <floating mkbound="151" mk="161" begin="994568" count="642" property="soft-wood">
                <massbody value="5.136" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-1.2" z="1.91" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0631696" v12="-3.33067e-19" v13="-9.57567e-19" />
                    <values v21="-3.33067e-19" v22="0.0631696" v23="-7.49401e-19" />
                    <values v31="-9.57567e-19" v32="-7.49401e-19" v33="0.058368" />
                </inertia>
            </floating>
            <floating mkbound="152" mk="162" begin="995210" count="642" property="soft-wood">
                <massbody value="5.136" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.98" z="1.91" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0631696" v12="-1.44329e-18" v13="-9.57567e-19" />
                    <values v21="-1.44329e-18" v22="0.0631696" v23="-8.32667e-20" />
                    <values v31="-9.57567e-19" v32="-8.32667e-20" v33="0.058368" />
                </inertia>
            </floating>
            <floating mkbound="153" mk="163" begin="995852" count="642" property="soft-wood">
                <massbody value="5.136" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.76" z="1.91" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0631696" v12="3.02536e-18" v13="-9.57567e-19" />
                    <values v21="3.02536e-18" v22="0.0631696" v23="-5.55112e-20" />
                    <values v31="-9.57567e-19" v32="-5.55112e-20" v33="0.058368" />
                </inertia>
            </floating>
            <floating mkbound="154" mk="164" begin="996494" count="642" property="soft-wood">
                <massbody value="5.136" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.54" z="1.91" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0631696" v12="-3.66374e-18" v13="-9.57567e-19" />
                    <values v21="-3.66374e-18" v22="0.0631696" v23="5.55112e-20" />
                    <values v31="-9.57567e-19" v32="5.55112e-20" v33="0.058368" />
                </inertia>
            </floating>
            <floating mkbound="155" mk="165" begin="997136" count="642" property="soft-wood">
                <massbody value="5.136" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.32" z="1.91" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0631696" v12="-1.38778e-18" v13="-9.57567e-19" />
                    <values v21="-1.38778e-18" v22="0.0631696" v23="1.249e-19" />
                    <values v31="-9.57567e-19" v32="1.249e-19" v33="0.058368" />
                </inertia>
            </floating>
            <floating mkbound="156" mk="166" begin="997778" count="642" property="soft-wood">
                <massbody value="5.136" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="-0.1" z="1.91" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0631696" v12="1.77636e-18" v13="-9.57567e-19" />
                    <values v21="1.77636e-18" v22="0.0631696" v23="-1.22125e-18" />
                    <values v31="-9.57567e-19" v32="-1.22125e-18" v33="0.058368" />
                </inertia>
            </floating>
            <floating mkbound="157" mk="167" begin="998420" count="642" property="soft-wood">
                <massbody value="5.136" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.12" z="1.91" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0631696" v12="8.60423e-19" v13="-9.57567e-19" />
                    <values v21="8.60423e-19" v22="0.0631696" v23="1.38778e-20" />
                    <values v31="-9.57567e-19" v32="1.38778e-20" v33="0.058368" />
                </inertia>
            </floating>
            <floating mkbound="158" mk="168" begin="999062" count="642" property="soft-wood">
                <massbody value="5.136" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.34" z="1.91" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0631696" v12="-8.88178e-18" v13="-9.57567e-19" />
                    <values v21="-8.88178e-18" v22="0.0631696" v23="1.11022e-18" />
                    <values v31="-9.57567e-19" v32="1.11022e-18" v33="0.058368" />
                </inertia>
            </floating>
            <floating mkbound="159" mk="169" begin="999704" count="642" property="soft-wood">
                <massbody value="5.136" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.56" z="1.91" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0631696" v12="-9.32587e-18" v13="-9.57567e-19" />
                    <values v21="-9.32587e-18" v22="0.0631696" v23="2.77556e-20" />
                    <values v31="-9.57567e-19" v32="2.77556e-20" v33="0.058368" />
                </inertia>
            </floating>
            <floating mkbound="160" mk="170" begin="1000346" count="642" property="soft-wood">
                <massbody value="5.136" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="0.78" z="1.91" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0631696" v12="1.47105e-18" v13="-9.57567e-19" />
                    <values v21="1.47105e-18" v22="0.0631696" v23="-8.32667e-20" />
                    <values v31="-9.57567e-19" v32="-8.32667e-20" v33="0.058368" />
                </inertia>
            </floating>
            <floating mkbound="161" mk="171" begin="1000988" count="642" property="soft-wood">
                <massbody value="5.136" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="1" z="1.91" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0631696" v12="-2.7478e-18" v13="-9.57567e-19" />
                    <values v21="-2.7478e-18" v22="0.0631696" v23="6.38378e-19" />
                    <values v31="-9.57567e-19" v32="6.38378e-19" v33="0.058368" />
                </inertia>
            </floating>
            <floating mkbound="162" mk="172" begin="1001630" count="642" property="soft-wood">
                <massbody value="5.136" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.3" y="1.22" z="1.91" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.0631696" v12="-1.33227e-18" v13="-9.57567e-19" />
                    <values v21="-1.33227e-18" v22="0.0631696" v23="1.11022e-18" />
                    <values v31="-9.57567e-19" v32="1.11022e-18" v33="0.058368" />
                </inertia>
            </floating>
            <properties>
                <links>
                    <link mk="10,20" property="steel" />
                    <link mk="61-172" property="soft-wood" />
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
            <dp value="0.02" units_comment="metres (m)" />
            <h value="0.034641016151" units_comment="metres (m)" />
            <b value="1428571.4286" units_comment="Pascal (Pa)" />
            <massbound value="0.008" units_comment="kg" />
            <massfluid value="0.008" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseBreakingWallMany_Domain_Actual.vtk" mk="10" mkbound="0" />
            <vtkfile name="CaseBreakingWallMany__Actual.vtk" mk="20,61-172" mkbound="10,51-162" />
        </vtkout>
    </execution>
</case>
